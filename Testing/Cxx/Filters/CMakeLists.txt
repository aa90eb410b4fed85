# The method as VTK filters (Logic/Filters): a VTK pipeline of the stage
# filters and the composite filter against fc::FlowCenterlinePipeline, bit for
# bit; re-execution of only the stages that changed; progress, abort, errors.
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/Output)
set(libraries FlowCenterlineFilters FlowCenterlinePipeline FlowCenterlinePhantoms VTK::IOXML)
flowcenterline_add_test(FiltersPipelineTest SOURCES FiltersPipelineTest.cxx LIBRARIES ${libraries})
flowcenterline_add_test(FiltersCompositeTest SOURCES FiltersCompositeTest.cxx LIBRARIES ${libraries})
flowcenterline_add_test(FiltersAbortTest SOURCES FiltersAbortTest.cxx LIBRARIES ${libraries})
flowcenterline_add_test(FiltersBadInputTest SOURCES FiltersBadInputTest.cxx LIBRARIES ${libraries})
flowcenterline_add_test(FiltersAortaTest SOURCES FiltersAortaTest.cxx LIBRARIES ${libraries})
