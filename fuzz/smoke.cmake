# fuzz_smoke_<target>: runs FUZZER over its seed corpus CORPUS, then RUNS mutations with a fixed
# seed. New corpus entries and crash artifacts go to WORK_DIR (emptied first), never into the
# repository's corpus. Fails when the fuzzer finds a crash, a leak or a property violation.
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR}/corpus ${WORK_DIR}/artifacts)
execute_process(
    COMMAND ${FUZZER} -seed=1 -runs=${RUNS} -max_len=4096 -timeout=10 -rss_limit_mb=2048
            -print_final_stats=1 -artifact_prefix=${WORK_DIR}/artifacts/ ${WORK_DIR}/corpus
            ${CORPUS}
    RESULT_VARIABLE result)
if(NOT result EQUAL 0)
    message(FATAL_ERROR "${FUZZER} failed (${result}); the input is in ${WORK_DIR}/artifacts/")
endif()
