"""The 208B's published performance (stall, climb, cruise, ceiling) measured on the model."""
