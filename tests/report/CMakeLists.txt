# scn report: the data side in C++, and the page itself in headless Chromium.
scn_add_test(test_report SOURCES test_report.cpp DEPS scn_test_scratch scn::scn_report scn::scn_runtime scn::scn_dsl)

# The page: a short run of the Table 3 arm, reported, opened in Chromium (screenshot pixels,
# the slider moves a body, no network request). Exit 77 = skipped (no chromium or node).
find_program(SCN_NODE_FOR_TESTS node)
if(TARGET scn)
  add_test(NAME report_page COMMAND ${SCN_NODE_FOR_TESTS} ${CMAKE_CURRENT_SOURCE_DIR}/page_test.mjs
           $<TARGET_FILE:scn> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/page)
  set_tests_properties(report_page PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600)
endif()
