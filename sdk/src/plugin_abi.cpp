// Compiled into every plugin by refinery_add_plugin(): the ABI version the plugin was
// built for. The loader reads it before touching anything else in the library.
#include <cstdint>

#include <boost/config.hpp>

#include "refinery/version.h"

#ifndef REFINERY_PLUGIN_ABI_OVERRIDE
#define REFINERY_PLUGIN_ABI_OVERRIDE REFINERY_PLUGIN_ABI_VERSION
#endif

extern "C" BOOST_SYMBOL_EXPORT const std::uint32_t refinery_plugin_abi_version =
    REFINERY_PLUGIN_ABI_OVERRIDE;
