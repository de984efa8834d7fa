#pragma once
// Temporary placeholder; the plugin module replaces it.
namespace rif { class Registry {}; }
