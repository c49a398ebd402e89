# The scene-loader fuzzer (docs/hardening.md): arbitrary bytes into
# whitted::parse_scene under ASan and UBSan. Run it with tests/fuzz/run.sh.
add_executable(scene_fuzzer scene_fuzzer.cpp)
target_link_libraries(scene_fuzzer PRIVATE whitted_core)
target_link_options(scene_fuzzer PRIVATE -fsanitize=fuzzer)
whitted_warnings(scene_fuzzer)
