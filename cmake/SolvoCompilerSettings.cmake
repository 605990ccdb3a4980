# Warnings and sanitizers for every solvo target (apply with solvo_target_settings).
set(SOLVO_SANITIZE "" CACHE STRING "Sanitizers, e.g. address;undefined")

function(solvo_target_settings target)
  target_compile_options(${target} PRIVATE
    $<$<COMPILE_LANGUAGE:CXX>:-Wall -Wextra -Wpedantic -Wshadow -Wno-unknown-pragmas>
    $<$<COMPILE_LANGUAGE:CUDA>:--extended-lambda --expt-relaxed-constexpr -Xcompiler=-Wall>)
  if(SOLVO_WARNINGS_AS_ERRORS)
    target_compile_options(${target} PRIVATE $<$<COMPILE_LANGUAGE:CXX>:-Werror>)
  endif()
  if(SOLVO_SANITIZE)
    list(JOIN SOLVO_SANITIZE "," san)
    target_compile_options(${target} PRIVATE $<$<COMPILE_LANGUAGE:CXX>:-fsanitize=${san} -fno-omit-frame-pointer>)
    target_link_options(${target} PRIVATE -fsanitize=${san})
  endif()
endfunction()
