# legged_project_target(TARGET): the compile options every project-owned
# target gets. Generated DDS code is built without them (it is not ours).
function(legged_project_target target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Werror)
  target_compile_definitions(${target} PRIVATE
    LEGGED_SOURCE_DIR="${LEGGED_SOURCE_DIR}")
endfunction()
