# tools: the surfcap program (subcommand dispatch only) and the scripts.
add_executable(surfcap surfcap.cc)
target_compile_definitions(surfcap PRIVATE SURFCAP_VERSION_STRING="${PROJECT_VERSION}")
target_link_libraries(surfcap PRIVATE surfcap_pipeline CLI11::CLI11)
