# scanshade compare on what it once got wrong: colour channels past the first, an array only the
# baseline has, and a --diff path that names an image being compared.
# -DSCANSHADE=... -DDATA=<source>/Data/Compare -DOUTPUT_DIR=...
file(REMOVE_RECURSE "${OUTPUT_DIR}")
file(MAKE_DIRECTORY "${OUTPUT_DIR}")
function(compare expected_status)
  execute_process(COMMAND "${SCANSHADE}" compare ${ARGN}
    RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT status EQUAL expected_status)
    message(FATAL_ERROR "compare ${ARGN}: status ${status}, expected ${expected_status}\n${out}${err}")
  endif()
  message(STATUS "compare ${ARGN}: ${status} ${out}${err}")
endfunction()

# Same red channel, green and blue 0 against 255: a difference under every option set.
compare(1 "${DATA}/red.png" "${DATA}/red-green-blue.png")
compare(1 "${DATA}/red.png" "${DATA}/red-green-blue.png" --exact)
compare(0 "${DATA}/red.png" "${DATA}/red.png" --exact)

# The baseline's Depth array is missing from the test, or the other way round: not identical.
set(diff "${OUTPUT_DIR}/arrays-diff.png")
compare(1 "${DATA}/intensity.vti" "${DATA}/intensity-depth.vti" --exact --diff "${diff}")
compare(1 "${DATA}/intensity-depth.vti" "${DATA}/intensity.vti" --exact)
compare(0 "${DATA}/intensity-depth.vti" "${DATA}/intensity-depth.vti" --exact)
if(NOT EXISTS "${diff}")
  message(FATAL_ERROR "no difference image for a failed exact comparison of two .vti files")
endif()

# A bit array differing in one value (vtkBitArray's value size is 0: a byte comparison of it
# always matched).
compare(1 "${DATA}/bits-a.vti" "${DATA}/bits-b.vti" --exact)
compare(0 "${DATA}/bits-a.vti" "${DATA}/bits-a.vti" --exact)

# --diff naming the test image or the baseline is refused before anything is written.
configure_file("${DATA}/red.png" "${OUTPUT_DIR}/test.png" COPYONLY)
file(SHA256 "${OUTPUT_DIR}/test.png" before)
compare(2 "${OUTPUT_DIR}/test.png" "${DATA}/red-green-blue.png" --diff "${OUTPUT_DIR}/test.png")
compare(2 "${DATA}/red-green-blue.png" "${OUTPUT_DIR}/test.png" --diff "${OUTPUT_DIR}/./test.png")
file(SHA256 "${OUTPUT_DIR}/test.png" after)
if(NOT before STREQUAL after)
  message(FATAL_ERROR "--diff overwrote an image being compared")
endif()
