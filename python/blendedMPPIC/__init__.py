"""blendedMPPIC post-processing and case writing, shared by test/ and validation/.

foamio           reads OpenFOAM fields and cloud files
segregationData  reads the segregation function object's tables (M, layers)
umf              U_mf of each type and of a mixture from v1912's drag laws
boxCase          writes a small box case (python3 -m blendedMPPIC.boxCase)
stability        the stability matrix (python3 -m blendedMPPIC.stability)

etc/caseFunctions puts the folder above this one on PYTHONPATH.
"""
