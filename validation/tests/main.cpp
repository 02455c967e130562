// Catch2 v2 entry point for test_validation.
#define CATCH_CONFIG_MAIN
#include <catch2/catch.hpp>
