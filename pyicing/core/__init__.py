"""What every other part stands on: errors and exit codes, units, paths, provenance, output writes."""
