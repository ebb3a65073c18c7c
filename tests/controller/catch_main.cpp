// Catch2's runner, from its header (Debian's catch2): the package's compiled main
// (libCatch2WithMain.a) is built for the build machine, not for a cross-build's target.
#define CATCH_CONFIG_MAIN
#include <catch2/catch.hpp>
