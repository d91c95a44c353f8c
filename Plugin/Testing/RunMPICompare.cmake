# ParaView.MPI.*: a pvbatch script over N ranks against 1 rank. Runs SCRIPT on 1 and on RANKS
# ranks (it writes OUT/ranks<n>-<name>.<EXT>), then requires each image named in SAME to be the
# 1-rank one bit for bit, and each named in DIFFERENT to differ: those show what the first
# comparison can tell (seams where ghost cells are missing).
# -DMPIEXEC=... -DPVBATCH=... -DSCRIPT=... -DPLUGIN=... -DSCANSHADE=... -DOUT=... -DRANKS=N
# -DEXT=vti|png -DSAME=a,b,... -DDIFFERENT=c,d,...
cmake_policy(SET CMP0057 NEW) # if(... IN_LIST ...)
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
string(REPLACE "," ";" same "${SAME}")
string(REPLACE "," ";" different "${DIFFERENT}")
foreach(name IN LISTS same different)
  execute_process(
    COMMAND "${SCANSHADE}" compare --exact "${OUT}/ranks${RANKS}-${name}.${EXT}" "${OUT}/ranks1-${name}.${EXT}"
    RESULT_VARIABLE result OUTPUT_VARIABLE output)
  if(name IN_LIST same AND NOT result EQUAL 0)
    message(FATAL_ERROR "${name}: the ${RANKS}-rank image differs from the 1-rank one\n${output}")
  elseif(name IN_LIST different AND NOT result EQUAL 1)
    message(FATAL_ERROR "${name}: the ${RANKS}-rank image should differ from the 1-rank one")
  endif()
endforeach()
