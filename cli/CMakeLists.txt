# The `scn` command. CLI11 is confined to main.cpp; each subcommand is a plain function.
find_package(CLI11 REQUIRED)
add_subdirectory(sweep)
add_subdirectory(report)
add_executable(scn main.cpp lint_command.cpp plan_command.cpp plugins_command.cpp plugin_support.cpp run_command.cpp
                   sweep_command.cpp statics_command.cpp report_command.cpp)
target_link_libraries(scn PRIVATE scn::scn_sweep scn::scn_dsl scn::scn_plugin scn::scn_runtime scn::scn_io scn::scn_report CLI11::CLI11 nlohmann_json::nlohmann_json)
scn_warnings(scn)
target_compile_definitions(scn PRIVATE SCN_VERSION="${PROJECT_VERSION}")
# The shipped plug-ins are found next to the executable (<build>/plugins); build them with it.
if(TARGET scn_actors)
  add_dependencies(scn scn_actors scn_forces scn_marine)
endif()
