# Python.* tests: the wrapped ScanShade::Filters (`from scanshade import ...`) in pvpython and
# pvbatch. Needs SCANSHADE_WRAP_PYTHON (on when ParaView is found).
if(NOT SCANSHADE_WRAP_PYTHON)
  return()
endif()
find_program(SCANSHADE_PVPYTHON_EXE pvpython)
find_program(SCANSHADE_PVBATCH_EXE pvbatch)
set(python_env "PYTHONPATH=${CMAKE_BINARY_DIR}/${SCANSHADE_PYTHON_DESTINATION}")
set(out "${CMAKE_CURRENT_BINARY_DIR}/Output")
file(MAKE_DIRECTORY "${out}")

if(SCANSHADE_PVPYTHON_EXE)
  add_test(NAME Python.ImportPvpython
    COMMAND "${SCANSHADE_PVPYTHON_EXE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestImport.py")
endif()
if(SCANSHADE_PVBATCH_EXE)
  add_test(NAME Python.ImportPvbatch
    COMMAND "${SCANSHADE_PVBATCH_EXE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestImport.py")
  add_test(NAME Python.RenderScene
    COMMAND "${SCANSHADE_PVBATCH_EXE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestRenderScene.py"
            "$<TARGET_FILE:scanshade>" "${out}")
endif()
foreach(test Python.ImportPvpython Python.ImportPvbatch Python.RenderScene)
  if(TEST ${test})
    set_tests_properties(${test} PROPERTIES ENVIRONMENT "${python_env}" LABELS "python")
  endif()
endforeach()
