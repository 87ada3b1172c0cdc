# tools: the surfcap program (subcommand dispatch in surfcap.cc, one file per subcommand in
# commands/) and the scripts.
add_executable(surfcap
  surfcap.cc
  commands/flags.cc
  commands/curvature.cc
  commands/analyze.cc
  commands/workpiece.cc
  commands/robot.cc
  commands/bench.cc
  commands/faces.cc
  commands/place.cc
  commands/path.cc
  commands/curvature_error.cc
)
target_compile_definitions(surfcap PRIVATE SURFCAP_VERSION_STRING="${PROJECT_VERSION}")
target_link_libraries(surfcap PRIVATE surfcap_pipeline surfcap_bench CLI11::CLI11)

# The allocator: jemalloc with transparent huge pages on everything it maps (allocator_config.cc).
# Not under the sanitizers, which bring their own allocator.
if(NOT SURFCAP_SANITIZE AND NOT SURFCAP_FUZZ)
  find_library(JEMALLOC_LIBRARY NAMES jemalloc REQUIRED)
  target_sources(surfcap PRIVATE allocator_config.cc)
  target_link_libraries(surfcap PRIVATE ${JEMALLOC_LIBRARY})
endif()
