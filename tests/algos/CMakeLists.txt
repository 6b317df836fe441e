# test_algos: added by the algos issue (one gtest binary for the folder, see tests/core).
