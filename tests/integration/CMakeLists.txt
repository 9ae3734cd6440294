# End-to-end tests: the coarse tutorials and mpsFoam's behaviour on bad input
# (casesTest.py, one ctest per test function), and ParaView's built-in
# OpenFOAM reader loading the MPS cloud. Alltest loads Make/foamEnvironment
# before ctest, so the OpenFOAM tools and mpsFoam are on PATH.
find_program(SYSTEM_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH REQUIRED)
find_program(PVPYTHON pvpython REQUIRED)
find_program(XVFB_RUN xvfb-run REQUIRED)

# The scripts import the validation package (validation/mpsvalidation) of
# this tree, whatever PYTHONPATH the caller's environment holds.
set(PACKAGE_PATH "PYTHONPATH=${MPSFOAM_DIR}/validation")

# One ctest PREFIX.NAME per test function of a script (harness.py: the
# script lists them with --list and runs one by name).
function(add_script_tests prefix script timeout)
    execute_process(
        COMMAND ${CMAKE_COMMAND} -E env ${PACKAGE_PATH} ${SYSTEM_PYTHON} ${script} --list
        OUTPUT_VARIABLE names OUTPUT_STRIP_TRAILING_WHITESPACE
        COMMAND_ERROR_IS_FATAL ANY)
    string(REPLACE "\n" ";" names "${names}")
    set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${script})
    foreach(name IN LISTS names)
        add_test(NAME ${prefix}.${name} COMMAND ${SYSTEM_PYTHON} ${script} ${name})
        set_tests_properties(${prefix}.${name} PROPERTIES LABELS "integration" TIMEOUT ${timeout}
            ENVIRONMENT "${PACKAGE_PATH}")
    endforeach()
endfunction()

add_script_tests(cases "${CMAKE_CURRENT_SOURCE_DIR}/casesTest.py" 900)
# Issue 16: each failure injected into a tiny case (failureTest.py), its
# message, exit code, files left behind and the restart it suggests; a few
# seconds each
add_script_tests(failure "${CMAKE_CURRENT_SOURCE_DIR}/failureTest.py" 600)
# mpsFoam -parallel against the serial run: each test runs two processes
add_script_tests(parallel "${CMAKE_CURRENT_SOURCE_DIR}/parallelTest.py" 900)
set_tests_properties(parallel.damBreak parallel.damBreakRestart parallel.hydrostaticTank parallel.slopeTank PROPERTIES PROCESSORS 2)
set_tests_properties(cases.mpsFoam_damBreak PROPERTIES FIXTURES_SETUP mpsDamBreakRun)
# The coarse flume runs take 3-6 minutes each on an idle machine; the
# timeout leaves room for a loaded one.
set_tests_properties(cases.mpsFoam_breakingWaveStep cases.interFoam_breakingWaveStep
    PROPERTIES FIXTURES_SETUP flumeRuns TIMEOUT 2400)
set_tests_properties(cases.flume_paddleFollowsTable cases.flume_waveAndImpact
    PROPERTIES FIXTURES_REQUIRED flumeRuns)
# The caisson on a rubble mound (issue 17), the same flume at 10 mm
set_tests_properties(cases.mpsFoam_caissonOnMound cases.interFoam_caissonOnMound
    PROPERTIES FIXTURES_SETUP moundRuns TIMEOUT 2400)
set_tests_properties(cases.caissonOnMound_impact PROPERTIES FIXTURES_REQUIRED moundRuns)
# Solitary-wave run-up on Synolakis's beach (issue 17) at 10 mm: about 3 min
# of CPU for MPS and 2 min for VOF on an idle machine
set_tests_properties(cases.mpsFoam_solitaryRunup cases.interFoam_solitaryRunup
    PROPERTIES FIXTURES_SETUP runupRuns TIMEOUT 2400)
set_tests_properties(cases.solitaryRunup_runup PROPERTIES FIXTURES_REQUIRED runupRuns)
# The coarse (20 mm) Zhou/Buchner dam breaks: about 60 s (MPS) and 90 s
# (VOF) of CPU, three times that in wall time on the loaded 2-core machine.
set_tests_properties(cases.mpsFoam_damBreakZhou cases.interFoam_damBreakZhou
    PROPERTIES TIMEOUT 2400)

add_test(NAME paraview.loadsMpsCloud
    COMMAND ${XVFB_RUN} -a -n 120 -s "-screen 0 1280x1024x24 -noreset" ${PVPYTHON}
        "${CMAKE_CURRENT_SOURCE_DIR}/paraviewLoadsCloud.py"
        "${MPSFOAM_DIR}/build/tests/runs/mpsFoam_damBreak/mpsFoam/damBreak" mpsCloud 0)
set_tests_properties(paraview.loadsMpsCloud PROPERTIES
    LABELS "integration" TIMEOUT 300 FIXTURES_REQUIRED mpsDamBreakRun
    RESOURCE_LOCK xvfb)

# ...and the decomposed cloud of mpsFoam -parallel (parallelTest's run)
add_test(NAME paraview.loadsDecomposedMpsCloud
    COMMAND ${XVFB_RUN} -a -n 125 -s "-screen 0 1280x1024x24 -noreset" ${PVPYTHON}
        "${CMAKE_CURRENT_SOURCE_DIR}/paraviewLoadsCloud.py"
        "${MPSFOAM_DIR}/build/tests/runs/parallel/damBreak/parallel/tutorials/mpsFoam/damBreak"
        mpsCloud 0 decomposed)
set_tests_properties(parallel.damBreak PROPERTIES FIXTURES_SETUP mpsParallelRun)
set_tests_properties(paraview.loadsDecomposedMpsCloud PROPERTIES
    LABELS "integration" TIMEOUT 300 FIXTURES_REQUIRED mpsParallelRun
    RESOURCE_LOCK xvfb)

# The side-by-side picture of an MPS case and its VOF twin renders offscreen.
set_tests_properties(cases.interFoam_damBreak PROPERTIES FIXTURES_SETUP vofDamBreakRun)
set(runs "${MPSFOAM_DIR}/build/tests/runs")
# Xvfb -noreset: pvpython opens the display, closes it and opens it again,
# and a server that resets when its last client leaves refuses the second
# open about half the time ("bad X server connection"). The three attempts
# stay for a server slow to start under load; the assertion, a non-empty
# PNG, is unchanged.
add_test(NAME paraview.sideBySide
    COMMAND sh -c "png=\"$1/snapshots/snapshot_0.200.png\"; rm -f \"$png\"; for attempt in 1 2 3; do ${XVFB_RUN} -a -n 130 -s '-screen 0 1280x1024x24 -noreset' ${PVPYTHON} \"$2\" --mps \"$1/mpsFoam_damBreak/mpsFoam/damBreak\" --vof \"$1/interFoam_damBreak/interFoam/damBreak\" --times 0.2 --out \"$1/snapshots\" && break; echo \"render attempt $attempt failed\"; sleep 3; done; test -s \"$png\""
        sh "${runs}" "${MPSFOAM_DIR}/validation/paraview/sideBySide.py")
set_tests_properties(paraview.sideBySide PROPERTIES
    LABELS "integration" TIMEOUT 300 FIXTURES_REQUIRED "mpsDamBreakRun;vofDamBreakRun"
    # xvfb-run -a picks a display number racily: one at a time, and each
    # test searches from its own number, so a server still shutting down
    # after the previous test is never reused
    RESOURCE_LOCK xvfb)

# The coarse speed-accuracy study and the coarse stability map's stable
# cells (studiesTest.py, issue 7): about 1 and 1 minute of CPU, one run at
# a time; the timeouts leave room for a loaded machine.  The flume check
# reads the coarse flume runs of cases.*_breakingWaveStep (no runs of its
# own).
add_script_tests(studies "${CMAKE_CURRENT_SOURCE_DIR}/studiesTest.py" 1800)
set_tests_properties(studies.flume_wallPeaks PROPERTIES FIXTURES_REQUIRED flumeRuns)
