# Compiler flags every rbcx target gets through rbcx_target_defaults(); third-party code
# (ImGui backends, stb) is compiled without them so "warnings clean" means our code.
if(RBCX_SANITIZE AND RBCX_TSAN)
  message(FATAL_ERROR "RBCX_SANITIZE and RBCX_TSAN cannot be combined: pick one")
endif()

set(RBCX_SAN_FLAGS "")
if(RBCX_SANITIZE)
  set(RBCX_SAN_FLAGS -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
elseif(RBCX_TSAN)
  set(RBCX_SAN_FLAGS -fsanitize=thread -fno-omit-frame-pointer)
endif()
if(RBCX_SAN_FLAGS)
  add_compile_options(${RBCX_SAN_FLAGS})
  add_link_options(${RBCX_SAN_FLAGS})
endif()
if(RBCX_ARCH)
  add_compile_options(-march=${RBCX_ARCH})
endif()

function(rbcx_target_defaults target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow)
  # No code of ours reads errno after a math call; without this every sqrt carries a branch to
  # the library call that would set it (measured: a fifth of the bending loop's time).
  target_compile_options(${target} PRIVATE -fno-math-errno)
  if(RBCX_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()
