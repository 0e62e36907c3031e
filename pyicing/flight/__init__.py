"""Flying the airplane: ice, pilot inputs, trim, linearization, modes, the files a trim is
flown from, and simulate()."""
