# Multi-process tests: real node processes over Fast DDS, each run on its own
# domain. They need the node binaries built first.
add_executable(graph_integration_test graph_test.cpp)
target_link_libraries(graph_integration_test PRIVATE usv_eval GTest::gtest_main)
target_include_directories(graph_integration_test PRIVATE ${CMAKE_SOURCE_DIR}/tests)
target_compile_definitions(graph_integration_test PRIVATE USV_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}")
add_dependencies(graph_integration_test usv usv_chart_node usv_radar_sim_node usv_planner_node usv_logger_node)
gtest_discover_tests(graph_integration_test DISCOVERY_TIMEOUT ${USV_GTEST_DISCOVERY_TIMEOUT} PROPERTIES LABELS integration)

add_test(NAME cli.bad_input COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_bad_input_test.sh ${CMAKE_RUNTIME_OUTPUT_DIRECTORY})
set_tests_properties(cli.bad_input PROPERTIES LABELS integration)

add_test(NAME launch.interrupt COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/launch_interrupt_test.sh ${CMAKE_RUNTIME_OUTPUT_DIRECTORY})
set_tests_properties(launch.interrupt PROPERTIES LABELS integration)

# A graph that cannot start says which match it lacks (15 s: the first report is at 10 s).
add_test(NAME launch.stall_report COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/stall_report_test.sh ${CMAKE_RUNTIME_OUTPUT_DIRECTORY})
set_tests_properties(launch.stall_report PROPERTIES LABELS integration TIMEOUT 60)

add_test(NAME cli.listings COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_listing_test.sh ${CMAKE_RUNTIME_OUTPUT_DIRECTORY})
set_tests_properties(cli.listings PROPERTIES LABELS integration)
# SIGKILL leaves a Fast DDS segment in /dev/shm; the next node's start removes it.
add_test(NAME dds.stale_shared_memory COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/stale_shm_test.sh ${CMAKE_RUNTIME_OUTPUT_DIRECTORY})
set_tests_properties(dds.stale_shared_memory PROPERTIES LABELS integration TIMEOUT 60)
# Data-parallel PPO: mpirun -np 2 usv train (skipped where the build has no MPI).
if(MPI_CXX_FOUND)
  add_test(NAME rl.data_parallel COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/data_parallel_test.sh ${CMAKE_RUNTIME_OUTPUT_DIRECTORY})
  set_tests_properties(rl.data_parallel PROPERTIES LABELS integration TIMEOUT 300 SKIP_RETURN_CODE 77)
  # Under ASan (tools/sanitize.sh asan) without the leak check: Open MPI 4.1 leaves ~120 kB of
  # its components' allocations at MPI_Finalize and unloads them, so LeakSanitizer's stacks end
  # in "<unknown module>" (no frame pointers past it) and no suppression can name them. ASan
  # and UBSan still watch both ranks; our training code's leaks are checked by the rl tests.
  if(USV_SANITIZE MATCHES "address")
    set_tests_properties(rl.data_parallel PROPERTIES
                         ENVIRONMENT_MODIFICATION "ASAN_OPTIONS=string_append::detect_leaks=0")
  endif()
endif()

add_test(NAME cli.chart_make_interrupt COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/chart_make_interrupt_test.sh ${CMAKE_RUNTIME_OUTPUT_DIRECTORY})
set_tests_properties(cli.chart_make_interrupt PROPERTIES LABELS integration TIMEOUT 120)
add_test(NAME cli.chart_import COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/chart_import_cli_test.sh ${CMAKE_RUNTIME_OUTPUT_DIRECTORY})
set_tests_properties(cli.chart_import PROPERTIES LABELS integration)
# SIGKILL of the respawnable nodes (planner, logger, chart) in a 200-episode run: every
# episode logged once, as undisturbed; the slow variant kills through 1000 episodes.
add_test(NAME launch.respawn COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/respawn_test.sh ${CMAKE_RUNTIME_OUTPUT_DIRECTORY} 200 7)
# In the default set since respawned nodes run over UDP (README "usv launch"): 13 of 13 runs
# passed at load 4-9 in 26-42 s. Each logger kill holds the simulator for the dead reader's
# 10 s lease, and under heavy load (two busy loops, load 13-70) a run once took 5.5 min, hence
# the timeout.
set_tests_properties(launch.respawn PROPERTIES LABELS integration TIMEOUT 600)
add_test(NAME launch.respawn_long COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/respawn_test.sh ${CMAKE_RUNTIME_OUTPUT_DIRECTORY} 1000 8 2 6)
set_tests_properties(launch.respawn_long PROPERTIES LABELS "integration;slow" TIMEOUT 600)
add_test(NAME launch.simulator_kill COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/simulator_kill_test.sh ${CMAKE_RUNTIME_OUTPUT_DIRECTORY})
set_tests_properties(launch.simulator_kill PROPERTIES LABELS integration TIMEOUT 60)

# Several hosts: the graph over UDP across network namespaces (ip netns, as root), with
# multicast discovery, static peers, a Fast DDS Discovery Server, and loss, delay and
# reordering from netem_relay (a user-space switch: this kernel has no sch_netem).
add_executable(netem_relay netem_relay.cpp)
# Root only: unprivileged they report "skipped" with the reason (exit 77), or fail when
# USV_NETNS_REQUIRED=1 (tools/test.sh sets it as root, so CI cannot skip them unseen).
foreach(mode multicast peers server netem)
  add_test(NAME multihost.${mode} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/multihost_test.sh ${CMAKE_RUNTIME_OUTPUT_DIRECTORY} ${mode} 5 3)
  set_tests_properties(multihost.${mode} PROPERTIES LABELS "integration;netns" TIMEOUT 300 SKIP_RETURN_CODE 77)
endforeach()
# DDS Security: a keystore made by `usv security` in a temp dir; the graph secured, an
# outsider and a node with other credentials refused, a recording with the recorder's
# enclave and a replay with the player's, and bad security input at a node's start.
add_executable(security_probe security_probe.cpp)
target_link_libraries(security_probe PRIVATE usv_dds)
add_test(NAME security.graph COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/security_test.sh ${CMAKE_RUNTIME_OUTPUT_DIRECTORY})
# Back in the default set: its stall (pairs of participants that never authenticated) was a
# race in Fast DDS 2.9, worked around by common/dds/src/fastdds_security_match_lock.cpp
# (README "Why the secured graph stalled"; 37-40 s beside two busy loops).
set_tests_properties(security.graph PROPERTIES LABELS integration TIMEOUT 300)
# 14 bare secured participants must all authenticate each other (91 pairs) and see each other's
# endpoints: without the match lock Fast DDS 2.9 left 10-15 of 153 pairs of an 18-participant
# mesh unauthenticated in every run (README "Why the secured graph stalled").
add_test(NAME security.mesh COMMAND bash ${CMAKE_SOURCE_DIR}/tools/secure_discovery_mesh.sh ${CMAKE_RUNTIME_OUTPUT_DIRECTORY} 14 15 secure)
set_tests_properties(security.mesh PROPERTIES LABELS integration TIMEOUT 90)
add_test(NAME security.bad_input COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/security_bad_input_test.sh ${CMAKE_RUNTIME_OUTPUT_DIRECTORY})
set_tests_properties(security.bad_input PROPERTIES LABELS integration TIMEOUT 60)
# dds.stale_shared_memory takes every new /dev/shm segment on the machine while its node
# starts for that node's: it failed once in a full run beside security.graph's dozen
# participants starting (alone it passed 6 of 6), so these do not run at the same time.
# Other processes on the machine can still disturb it.
set_tests_properties(dds.stale_shared_memory security.graph security.mesh security.bad_input PROPERTIES RESOURCE_LOCK dev_shm_segments)
# Several vessels in one domain (config/launch/fleet.yaml, namespaces /usv1 ... /usv8): the
# 2-vessel cut of the file in the default set, the whole 8-vessel fleet in the slow set.
add_executable(fleet_integration_test fleet_test.cpp)
target_link_libraries(fleet_integration_test PRIVATE usv_eval yaml-cpp GTest::gtest_main)
target_include_directories(fleet_integration_test PRIVATE ${CMAKE_SOURCE_DIR}/tests)
target_compile_definitions(fleet_integration_test PRIVATE USV_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}")
add_dependencies(fleet_integration_test usv usv_chart_node usv_radar_sim_node usv_planner_node usv_logger_node)
add_test(NAME Fleet.TwoVesselsAreEachLoggedOnceAsOneVesselRunsOfTheirSeeds
         COMMAND fleet_integration_test --gtest_filter=Fleet.TwoVessels*)
set_tests_properties(Fleet.TwoVesselsAreEachLoggedOnceAsOneVesselRunsOfTheirSeeds PROPERTIES LABELS integration TIMEOUT 300)
add_test(NAME Fleet.TwoSecuredVesselsAreEachLoggedOnceAsOneVesselRunsOfTheirSeeds
         COMMAND fleet_integration_test --gtest_filter=Fleet.TwoSecuredVessels*)
# Not beside the other secured tests: in one full -j2 run its planner's /rosout lines missed the
# logger (the planner's exit flush waits 1 s for a match, and the two had not finished their
# handshake) while another secured test ran beside it.
set_tests_properties(Fleet.TwoSecuredVesselsAreEachLoggedOnceAsOneVesselRunsOfTheirSeeds PROPERTIES LABELS integration TIMEOUT 300
                     RESOURCE_LOCK dev_shm_segments)
add_test(NAME Fleet.EightSecuredVesselsAreEachLoggedOnceAsOneVesselRunsOfTheirSeeds
         COMMAND fleet_integration_test --gtest_filter=Fleet.EightSecuredVessels*)
set_tests_properties(Fleet.EightSecuredVesselsAreEachLoggedOnceAsOneVesselRunsOfTheirSeeds PROPERTIES LABELS "integration;slow" TIMEOUT 600)
add_test(NAME Fleet.EightVesselsAreEachLoggedOnceAsOneVesselRunsOfTheirSeeds
         COMMAND fleet_integration_test --gtest_filter=Fleet.EightVessels*)
set_tests_properties(Fleet.EightVesselsAreEachLoggedOnceAsOneVesselRunsOfTheirSeeds PROPERTIES LABELS "integration;slow" TIMEOUT 600)
# usv eval --gpx against the GPX 1.1 schema (xmllint; tools/install_deps.sh fetches the schema).
add_test(NAME cli.gpx_schema COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/gpx_schema_test.sh ${CMAKE_RUNTIME_OUTPUT_DIRECTORY})
set_tests_properties(cli.gpx_schema PROPERTIES LABELS integration TIMEOUT 120)
# usv eval --video, read back by ffprobe (skipped without ffmpeg).
add_test(NAME rl.training_trajectory COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/training_trajectory_test.sh ${CMAKE_RUNTIME_OUTPUT_DIRECTORY})
set_tests_properties(rl.training_trajectory PROPERTIES LABELS "integration;slow" TIMEOUT 900 SKIP_RETURN_CODE 77)
add_test(NAME cli.suite COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/suite_cli_test.sh ${CMAKE_RUNTIME_OUTPUT_DIRECTORY})
set_tests_properties(cli.suite PROPERTIES LABELS integration TIMEOUT 120)
add_test(NAME tools.tune_policy_setting COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tune_policy_setting_test.sh ${CMAKE_RUNTIME_OUTPUT_DIRECTORY})
set_tests_properties(tools.tune_policy_setting PROPERTIES LABELS integration TIMEOUT 180)
add_test(NAME cli.eval_video COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/video_cli_test.sh ${CMAKE_RUNTIME_OUTPUT_DIRECTORY})
set_tests_properties(cli.eval_video PROPERTIES LABELS integration TIMEOUT 120 SKIP_RETURN_CODE 77)
