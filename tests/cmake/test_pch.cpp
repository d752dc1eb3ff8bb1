// The target that compiles the test executables' precompiled header once (tests/CMakeLists.txt);
// it has no tests of its own.
