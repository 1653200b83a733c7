flexb_module(NAME output SOURCES output.cpp shortest.cpp progress.cpp plot.cpp USES contracts)
# {fmt} (Debian libfmt-dev) for the Dragonbox shortest digits of shortest.cpp, header-only: no
# shared library loaded at every start (NFR-CLI-1). Its internals are the module's secret.
find_package(fmt 9 REQUIRED)
target_link_libraries(flexb_output PRIVATE fmt::fmt-header-only)
# Dragonbox's full table of cached powers of ten (619 entries of 16 bytes) instead of every
# 27th entry and a recovery by two 64-bit products per conversion: the same entries, so the
# same digits, about 20 instructions fewer per double (NFR-OUT-1).
target_compile_definitions(flexb_output PRIVATE FMT_USE_FULL_CACHE_DRAGONBOX=1)

# The plotter: tools/plot.py run by a Python 3 that has matplotlib. Prefer the interpreter CMake
# found; fall back to Debian's /usr/bin/python3 (python3-matplotlib) when that one lacks it.
set(flexb_python ${Python3_EXECUTABLE})
execute_process(COMMAND ${flexb_python} -c "import matplotlib"
                RESULT_VARIABLE flexb_no_matplotlib OUTPUT_QUIET ERROR_QUIET)
if(flexb_no_matplotlib AND EXISTS /usr/bin/python3)
  set(flexb_python /usr/bin/python3)
endif()
target_compile_definitions(flexb_output PRIVATE
  FLEXB_PYTHON="${flexb_python}" FLEXB_PLOT_SCRIPT="${PROJECT_SOURCE_DIR}/tools/plot.py")
