# Unit tests mirror the targets they test; integration suites carry their own
# labels (integration, netns, container).
set(umbra_test_dirs core report fuzz)
if(UMBRA_BUILD_DDS)
  list(APPEND umbra_test_dirs security transport agent sim supervisor cli integration netns container)
endif()
foreach(dir ${umbra_test_dirs})
  add_subdirectory(${dir})
endforeach()

get_property(umbra_unit_tests GLOBAL PROPERTY UMBRA_UNIT_TESTS)
add_custom_target(unit_tests DEPENDS ${umbra_unit_tests})
