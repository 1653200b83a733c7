// toml++'s implementation (the parser, the node types' out-of-line members, the formatters),
// compiled here once, as the static library tomlplusplus_compiled, for every user of
// <toml++/toml.h> in flexb (they see the declarations only, TOML_HEADER_ONLY=0), so that flexb
// links no libtomlplusplus.so:
// one shared library fewer to map and relocate at every start (NFR-CLI-1).
#define TOML_IMPLEMENTATION
#include <toml++/toml.h>
