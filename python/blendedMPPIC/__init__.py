"""blendedMPPIC post-processing and case writing, shared by test/ and validation/.

Readers:
foamio           OpenFOAM fields and cloud files
segregationData  the segregation function object's tables (M, layers)
budget           the momentumBudget function object's table
umf              U_mf of each type and of a mixture from v1912's drag laws

Case writing and checks (python3 -m blendedMPPIC.<module>):
boxCase          a small box case
stability        the stability matrix
docs             the generated blocks and cited numbers of the docs

What the validation studies compute from their runs (validation/lib calls
them; each module's docstring gives its arguments):
sweep, sweepVsDEM            a velocity sweep, and against the DEM
compareRuns, demTrend        runs of one scene over a window, and over U
calibrate, constraints,      the blending ramps' calibration, A2 and A3,
  pickSetting                  the pick among settings
speedAccuracy, benchmark     cost against error, and the cost table
bamVsStock, blowUps,         layer profiles, blow-ups, unchanged M,
  unchanged, interface,        the settling interface, U_mf by
  defluidize, slipStats        defluidization, the slip between the types

etc/caseFunctions puts the folder above this one on PYTHONPATH.
"""
