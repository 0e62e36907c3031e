"""The JSBSim model and running it: the checked model, the property catalog, what a run
records, the envelope, the script lint, and running a script."""
