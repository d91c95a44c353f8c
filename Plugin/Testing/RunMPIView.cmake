# ParaView.MPI.View: the Scanline Surface over N ranks against 1 rank (run inside xvfb-run).
# -DMPIEXEC=... -DPVBATCH=... -DSCRIPT=... -DPLUGIN=... -DSCANSHADE=... -DOUT=... -DRANKS=N
file(REMOVE_RECURSE "${OUT}")
file(MAKE_DIRECTORY "${OUT}")
foreach(ranks 1 ${RANKS})
  execute_process(
    COMMAND "${MPIEXEC}" --allow-run-as-root --oversubscribe -np ${ranks}
            "${PVBATCH}" "${SCRIPT}" "${PLUGIN}" "${OUT}" "ranks${ranks}"
    RESULT_VARIABLE result TIMEOUT 150)
  if(NOT result EQUAL 0)
    message(FATAL_ERROR "pvbatch on ${ranks} rank(s) failed: ${result}")
  endif()
endforeach()
# Normals averaged upstream over the ghost cells: the 1-rank screenshot, bit for bit.
execute_process(
  COMMAND "${SCANSHADE}" compare --exact "${OUT}/ranks${RANKS}-upstream.png" "${OUT}/ranks1-upstream.png"
  RESULT_VARIABLE result)
if(NOT result EQUAL 0)
  message(FATAL_ERROR "upstream normals: the ${RANKS}-rank screenshot differs from the 1-rank one")
endif()
# The mapper's own averaged normals miss the other pieces' triangles: the comparison can tell.
execute_process(
  COMMAND "${SCANSHADE}" compare --exact "${OUT}/ranks${RANKS}-mapper.png" "${OUT}/ranks1-mapper.png"
  RESULT_VARIABLE result OUTPUT_QUIET)
if(NOT result EQUAL 1)
  message(FATAL_ERROR "mapper normals: the ${RANKS}-rank screenshot should show seams")
endif()
