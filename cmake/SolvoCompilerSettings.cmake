# Warnings and sanitizers for every solvo target (apply with solvo_target_settings).
set(SOLVO_SANITIZE "" CACHE STRING "Sanitizers, e.g. address;undefined")

# CUDA kernels use the GPU's fast float division and square root (--use_fast_math: about 2
# ulp instead of IEEE rounding, denormals flushed to zero, the hardware's exp and pow). The
# SPH sums divide and take a root for every neighbour; on an H100 this runs the dam break
# at 100k particles 36 % faster and at 1M 37 %
# (bench/results/dam-break-h100-2026-12-13-b673d5f.json).
# isfinite() stays exact, so the divergence guard is unaffected; the OpenMP backend keeps
# IEEE arithmetic and stays the reference the CUDA results are tested against. The option
# SOLVO_CUDA_FAST_MATH (CMakeLists.txt) turns it off.

function(solvo_target_settings target)
  target_compile_options(${target} PRIVATE
    $<$<COMPILE_LANGUAGE:CXX>:-Wall -Wextra -Wpedantic -Wshadow -Wno-unknown-pragmas>
    $<$<COMPILE_LANGUAGE:CUDA>:--extended-lambda --expt-relaxed-constexpr -Xcompiler=-Wall>)
  if(SOLVO_CUDA_FAST_MATH)
    target_compile_options(${target} PRIVATE $<$<COMPILE_LANGUAGE:CUDA>:--use_fast_math>)
  endif()
  if(SOLVO_WARNINGS_AS_ERRORS)
    target_compile_options(${target} PRIVATE $<$<COMPILE_LANGUAGE:CXX>:-Werror>)
  endif()
  if(SOLVO_SANITIZE)
    list(JOIN SOLVO_SANITIZE "," san)
    # UBSan's vptr check makes libsolvo refer to the backends' type information (its kernels,
    # compiled per backend, cast to the backend's class), which lives in the backend
    # libraries that depend on libsolvo: a program that links libsolvo alone would not link.
    # Every other check of `undefined` stays on.
    set(no_vptr)
    if("undefined" IN_LIST SOLVO_SANITIZE)
      set(no_vptr -fno-sanitize=vptr)
    endif()
    target_compile_options(${target} PRIVATE
      $<$<COMPILE_LANGUAGE:CXX>:-fsanitize=${san} ${no_vptr} -fno-omit-frame-pointer>)
    target_link_options(${target} PRIVATE -fsanitize=${san} ${no_vptr})
  endif()
endfunction()
