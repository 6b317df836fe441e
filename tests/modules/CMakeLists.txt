# test_modules: added by the modules issue (one gtest binary for the folder, see tests/core).
