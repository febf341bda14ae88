# Hostile input to every command, run as real processes: each refusal is exit status 2, one
# line on stderr, nothing on stdout, no file created or changed. Nothing here renders.
gimbal_gtest(hostile_input_tests cpu SOURCES hostile_input_test.cpp LIBS gimbal_test_support)
target_compile_definitions(hostile_input_tests PRIVATE GIMBAL_LAB_EXE="$<TARGET_FILE:gimbal-lab>")
add_dependencies(hostile_input_tests gimbal-lab)

# Output paths and stdout (issue 20): devices made with mknod in a temporary directory, links,
# a full and a closed stdout. One case renders a snapshot (OSMesa).
gimbal_gtest(output_tests gl SOURCES output_test.cpp LIBS gimbal_test_support gimbal_files)
target_compile_definitions(output_tests PRIVATE GIMBAL_LAB_EXE="$<TARGET_FILE:gimbal-lab>")
add_dependencies(output_tests gimbal-lab)
