"""The secondary fan of a decorated surface: cones of triangulations, the traversal."""
