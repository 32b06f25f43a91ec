"""Decorated ideal triangulations: combinatorics, lengths, flips, the Delaunay condition."""
