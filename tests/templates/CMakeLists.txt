# `relact new-activity`: refusals, and the generated plain and threaded plugins built as if they
# sat in this source tree under plugins/ (against this build tree) and their suites run.
add_test(NAME templates.new_activity
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_template_test.sh $<TARGET_FILE:relact>
          ${CMAKE_BINARY_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/in_tree_wrapper)
set_tests_properties(templates.new_activity PROPERTIES TIMEOUT 600)
