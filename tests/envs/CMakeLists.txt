# test_envs: added by the envs issue (one gtest binary for the folder, see tests/core).
