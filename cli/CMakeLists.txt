# The `scn` command. CLI11 is confined to main.cpp; each subcommand is a plain function.
find_package(CLI11 REQUIRED)
add_executable(scn main.cpp lint_command.cpp plan_command.cpp)
target_link_libraries(scn PRIVATE scn::scn_dsl CLI11::CLI11 nlohmann_json::nlohmann_json)
scn_warnings(scn)
