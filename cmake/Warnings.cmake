# Warnings on for the project's own targets; the goal is zero (errors with ARDRONE_WERROR).
function(ardrone_set_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic)
  if(ARDRONE_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()
