# Unit tests of the VTK-free core: they link the core alone.
foreach(test IN ITEMS TestFrameReuse TestHiddenBackFaces TestIllumination TestKernelEquivalence
    TestRasterizerCoverage TestRenderer TestTriangleIds)
  add_executable(${test} ${test}.cxx)
  target_link_libraries(${test} PRIVATE ScanShadeCore)
  find_package(Threads REQUIRED)
  target_link_libraries(${test} PRIVATE Threads::Threads)
  string(REPLACE "Test" "" name "${test}")
  add_test(NAME Core.${name} COMMAND ${test})
  set_tests_properties(Core.${name} PROPERTIES LABELS "unit")
endforeach()

# The build checks that the batched lighting loops vectorise (GCC's report; other compilers
# vectorise them too but report differently).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  add_test(NAME Core.Vectorisation
    COMMAND ${CMAKE_COMMAND}
      -D "COMPILER=${CMAKE_CXX_COMPILER}"
      -D "SOURCE=${PROJECT_SOURCE_DIR}/Filters/Core/Renderer.cxx"
      -D "OPTIONS=$<JOIN:$<TARGET_PROPERTY:ScanShadeCore,COMPILE_OPTIONS>,|>"
      -D "INCLUDES=$<JOIN:$<TARGET_PROPERTY:ScanShadeCore,INCLUDE_DIRECTORIES>,|>"
      -D "WORK=${CMAKE_CURRENT_BINARY_DIR}/Vectorisation"
      -P ${CMAKE_CURRENT_SOURCE_DIR}/CheckVectorisation.cmake)
  set_tests_properties(Core.Vectorisation PROPERTIES LABELS "unit")
endif()
