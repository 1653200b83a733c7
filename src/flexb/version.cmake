# Writes the commit the flexb command is built from into a generated header, at build time
# (the custom target flexb_build_commit_header of src/flexb/CMakeLists.txt runs this on every
# build). The header is rewritten only when its text changes, so an unchanged commit rebuilds
# nothing and a new commit (or a change of the working tree's dirtiness) recompiles one file.
#   cmake -DSOURCE_DIR=<repository> -DOUTPUT=<header> [-DGIT=<git>] -P version.cmake
set(commit "unknown commit")
if(GIT)
  execute_process(COMMAND ${GIT} -C ${SOURCE_DIR} describe --always --dirty
                  OUTPUT_VARIABLE described OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET
                  RESULT_VARIABLE failed)
  if(NOT failed AND described)
    set(commit "commit ${described}")
  endif()
endif()
set(text "// Generated at build time by src/flexb/version.cmake: do not edit.
#pragma once

namespace flexb::cli {
/// The commit the flexb command was built from (git describe --always --dirty).
inline constexpr const char* kBuildCommit = \"${commit}\";
}  // namespace flexb::cli
")
set(old "")
if(EXISTS ${OUTPUT})
  file(READ ${OUTPUT} old)
endif()
if(NOT old STREQUAL text)
  file(WRITE ${OUTPUT} "${text}")
endif()
