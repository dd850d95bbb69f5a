# Warnings as errors on our own targets only (never on Debian's headers, which
# are included as system headers through their imported targets).
function(gimbal_warnings target)
  target_compile_options(${target} PRIVATE
    -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion -Werror)
endfunction()
