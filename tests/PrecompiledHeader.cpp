// The translation unit that builds the studio tests' precompiled header (tests/CMakeLists.txt).
