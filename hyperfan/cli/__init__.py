"""The command line: thin argument parsing over the public library (``hyperfan --help``)."""
