# The same scene with 1, 2 and 3 threads: every array of the VTI output bit-identical.
file(MAKE_DIRECTORY "${OUTPUT_DIR}")
foreach(mode IN ITEMS flat gouraud phong)
  foreach(threads IN ITEMS 1 2 3)
    execute_process(COMMAND "${SCANSHADE}" render --source torus --resolution 60 --size 640x360
        --mode ${mode} --light 2,3,4 --light -3,1,2,0.5 --attenuation lecture --threads ${threads}
        -o "${OUTPUT_DIR}/threads-${mode}-${threads}.vti"
      RESULT_VARIABLE result ERROR_VARIABLE err)
    if(NOT result EQUAL 0)
      message(FATAL_ERROR "render failed: ${err}")
    endif()
  endforeach()
  foreach(threads IN ITEMS 2 3)
    execute_process(COMMAND "${SCANSHADE}" compare --exact
        "${OUTPUT_DIR}/threads-${mode}-${threads}.vti" "${OUTPUT_DIR}/threads-${mode}-1.vti"
      RESULT_VARIABLE result OUTPUT_VARIABLE out)
    message(STATUS "${out}")
    if(NOT result EQUAL 0)
      message(FATAL_ERROR "${mode}: ${threads} threads differ from 1")
    endif()
  endforeach()
endforeach()
