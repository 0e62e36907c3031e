"""The command line: the parser, the flight commands and their text tables."""
