# legged_project_target(TARGET): the compile options every project-owned
# target gets. Generated DDS code is built without them (it is not ours).
#
# LEGGED_WERROR (default ON): warnings are errors.
# LEGGED_SANITIZE (default empty): a list for -fsanitize=, e.g.
#   -DLEGGED_SANITIZE=address,undefined; applied to every target, generated
#   code and links included (`./run test --sanitize` builds with it).
option(LEGGED_WERROR "treat warnings as errors in project targets" ON)
set(LEGGED_SANITIZE "" CACHE STRING "sanitizers for -fsanitize= (e.g. address,undefined); empty: none")

if(LEGGED_SANITIZE)
  add_compile_options(-fsanitize=${LEGGED_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${LEGGED_SANITIZE})
endif()

function(legged_project_target target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wshadow -Wnon-virtual-dtor -Wpedantic)
  if(LEGGED_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
  target_compile_definitions(${target} PRIVATE
    LEGGED_SOURCE_DIR="${LEGGED_SOURCE_DIR}")
endfunction()
