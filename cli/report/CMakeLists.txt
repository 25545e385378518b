# scn report: results folder → one offline HTML page and a VTK series (docs/report.md).
# The page's script is bundled from web/src with esbuild from web/node_modules (installed by
# scripts/setup.sh with `npm ci`); the bundle, the style and the template go to
# <build>/cli/report/assets, whose path is compiled in, and are installed to share/scn/report.
scn_add_library(scn_report SOURCES src/results.cpp src/page.cpp src/vtk.cpp src/model_json.cpp src/sweep_page.cpp
  DEPS scn::scn_dsl scn::scn_io nlohmann_json::nlohmann_json)

set(SCN_REPORT_ASSETS_DIR ${CMAKE_CURRENT_BINARY_DIR}/assets)
target_compile_definitions(scn_report PRIVATE SCN_REPORT_BUILD_ASSETS="${SCN_REPORT_ASSETS_DIR}")

set(web ${CMAKE_CURRENT_SOURCE_DIR}/web)
find_program(SCN_NODE node)
set(esbuild ${web}/node_modules/esbuild/bin/esbuild)
if(SCN_NODE AND EXISTS ${esbuild} AND EXISTS ${web}/node_modules/three AND EXISTS ${web}/node_modules/uplot)
  file(GLOB page_sources CONFIGURE_DEPENDS ${web}/src/*.js)
  add_custom_command(
    OUTPUT ${SCN_REPORT_ASSETS_DIR}/report.js ${SCN_REPORT_ASSETS_DIR}/report.css ${SCN_REPORT_ASSETS_DIR}/template.html
    COMMAND ${CMAKE_COMMAND} -E make_directory ${SCN_REPORT_ASSETS_DIR}
    COMMAND ${esbuild} ${web}/src/main.js --bundle --minify --format=iife --target=es2020 --legal-comments=none
            --log-level=warning --outfile=${SCN_REPORT_ASSETS_DIR}/report.js
    COMMAND ${CMAKE_COMMAND} -E cat ${web}/node_modules/uplot/dist/uPlot.min.css ${web}/report.css
            > ${SCN_REPORT_ASSETS_DIR}/report.css
    COMMAND ${CMAKE_COMMAND} -E copy ${web}/template.html ${SCN_REPORT_ASSETS_DIR}/template.html
    DEPENDS ${page_sources} ${web}/report.css ${web}/template.html ${web}/package-lock.json
    WORKING_DIRECTORY ${web}
    COMMENT "Bundling the report page (esbuild: three.js, uPlot, dagre)")
  add_custom_target(scn_report_assets ALL DEPENDS ${SCN_REPORT_ASSETS_DIR}/report.js)
  add_dependencies(scn_report scn_report_assets)
  install(FILES ${SCN_REPORT_ASSETS_DIR}/report.js ${SCN_REPORT_ASSETS_DIR}/report.css ${SCN_REPORT_ASSETS_DIR}/template.html
          DESTINATION share/scn/report)
else()
  message(WARNING "scn report: ${web}/node_modules is missing (run scripts/setup.sh); `scn report` will say so when run")
endif()
