# fuzz/: the libFuzzer target for the deck reader (top-level SPH_FUZZ, in the
# address,undefined tree that ./build.sh test builds; README.md "Testing").
add_executable(fuzz_deck fuzz_deck.cpp)
target_link_libraries(fuzz_deck PRIVATE sph_driver)
target_link_options(fuzz_deck PRIVATE -fsanitize=fuzzer)
target_compile_options(fuzz_deck PRIVATE -fsanitize=fuzzer)
