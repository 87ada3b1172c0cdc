# libFuzzer targets for every input path through surfcap's own loading code (tools/fuzz.sh runs them).
foreach(target fuzz_input_validation fuzz_xyz fuzz_config fuzz_json fuzz_load_surface)
  add_executable(${target} ${target}.cc)
  target_link_libraries(${target} PRIVATE surfcap_pipeline)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
