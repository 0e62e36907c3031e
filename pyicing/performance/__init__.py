"""The 208B's published performance (stall, climb, cruise, ceiling) measured on the model, and
the powerplant XML's numbers: their data, the propeller model, the tables printed, the fit."""
