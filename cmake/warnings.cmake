# Warnings live on an INTERFACE target linked PRIVATE by every layer (STYLE 10).
add_library(dmsnav_warnings INTERFACE)
add_library(dmsnav::warnings ALIAS dmsnav_warnings)
target_compile_options(dmsnav_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow
                       $<$<BOOL:${DMSNAV_WERROR}>:-Werror>)
# GCC 12 reports -Wrestrict false positives inside libstdc++'s std::string operator+ at -O3
# (GCC bug 105329); they are not about dmsnav's code.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  target_compile_options(dmsnav_warnings INTERFACE -Wno-restrict)
endif()

# -ffp-contract=off: optimisation must not change the floating-point results the determinism
# tests pin (Box2D does the same).
add_compile_options(-ffp-contract=off)

if(DMSNAV_SANITIZE)
  # ASan's instrumentation makes GCC 12 report -Wmaybe-uninitialized inside libstdc++ (std::regex,
  # std::function); those are false positives, and the release build keeps the warning.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    target_compile_options(dmsnav_warnings INTERFACE -Wno-maybe-uninitialized)
  endif()
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
