# man pages: each is linted by mandoc and its EXAMPLES run as tests (tests/CMakeLists.txt).
