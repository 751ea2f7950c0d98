# Benchmarks: Google Benchmark programs for the cores, and the
# match-throughput benchmark that plays a real match over DDS.
add_executable(core_benchmarks core_benchmarks.cpp)
target_link_libraries(core_benchmarks PRIVATE legged_worldsim_core legged_robot_core benchmark::benchmark)
target_include_directories(core_benchmarks PRIVATE ${CMAKE_SOURCE_DIR})
legged_project_target(core_benchmarks)

add_executable(match_throughput match_throughput.cpp)
target_link_libraries(match_throughput PRIVATE legged_eval_targets nlohmann_json::nlohmann_json)
target_compile_definitions(match_throughput PRIVATE LEGGED_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}")
legged_project_target(match_throughput)
add_dependencies(match_throughput legged)

add_executable(localisation_bench localisation_bench.cpp)
target_link_libraries(localisation_bench PRIVATE legged_localisers benchmark::benchmark)
legged_project_target(localisation_bench)

add_executable(vision_bench vision_bench.cpp)
target_link_libraries(vision_bench PRIVATE legged_vision benchmark::benchmark)
legged_project_target(vision_bench)
include(${CMAKE_SOURCE_DIR}/tests/unit/robot/vision/find_opencv.cmake)
target_link_libraries(vision_bench PRIVATE legged_vision_opencv)

add_executable(pwalk_bench pwalk_bench.cpp)
target_link_libraries(pwalk_bench PRIVATE legged_pwalk benchmark::benchmark)
legged_project_target(pwalk_bench)

add_executable(image_camera_bench image_camera_bench.cpp)
target_link_libraries(image_camera_bench PRIVATE legged_worldsim_core benchmark::benchmark)
legged_project_target(image_camera_bench)

add_executable(legs_bench legs_bench.cpp)
target_link_libraries(legs_bench PRIVATE legged_worldsim_core legged_pwalk benchmark::benchmark)
target_include_directories(legs_bench PRIVATE ${CMAKE_SOURCE_DIR})
legged_project_target(legs_bench)

add_executable(planner_bench planner_bench.cpp)
target_link_libraries(planner_bench PRIVATE legged_robot_core benchmark::benchmark)
legged_project_target(planner_bench)

# Object recognition (robots included) on rendered, classified frames.
add_executable(recognition_bench recognition_bench.cpp)
target_link_libraries(recognition_bench PRIVATE legged_robot_core legged_frame_tools benchmark::benchmark)
legged_project_target(recognition_bench)
add_dependencies(recognition_bench default_colour_table)

# The chaos soak (docs/reliability.md): chaos matches and their undisturbed twins over DDS.
add_executable(chaos_soak chaos_soak.cpp)
target_link_libraries(chaos_soak PRIVATE nlohmann_json::nlohmann_json)
target_compile_definitions(chaos_soak PRIVATE LEGGED_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}")
legged_project_target(chaos_soak)
add_dependencies(chaos_soak legged)

# The world journal: its cost in ticks/s over DDS (matches with and without
# worldsim --journal) and the replay time of a full match's journal.
add_executable(journal_replay journal_replay.cpp)
target_link_libraries(journal_replay PRIVATE legged_worldsim_journal nlohmann_json::nlohmann_json)
target_compile_definitions(journal_replay PRIVATE LEGGED_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}")
legged_project_target(journal_replay)
add_dependencies(journal_replay worldsim referee robot)

# The match view's cost (launch/view): matches with and without --view and a page, side by side.
add_executable(view_cost view_cost.cpp)
target_link_libraries(view_cost PRIVATE legged_eval_targets nlohmann_json::nlohmann_json Threads::Threads)
target_compile_definitions(view_cost PRIVATE LEGGED_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}")
legged_project_target(view_cost)
add_dependencies(view_cost legged)
