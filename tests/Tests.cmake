# The registry of ctest tests: every suite at 1 and 2 ranks unless said otherwise.
shrike_gtest(Errors LABELS unit RANKS 1)
shrike_gtest(Exodus LABELS unit)
shrike_gtest(MeshGen LABELS unit RANKS 1)
