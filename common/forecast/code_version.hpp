// The code version a cached response grid is keyed by (response_cache.hpp): "model3-" (model2:
// since the tie cells, session 7; model3: the tie rings) and the first 16 hex digits of a SHA-256 over the sources of
// the physics, geometry, tracer, optimiser and forecast libraries, computed by the build. Any
// change to them makes old caches stale.
#pragma once

namespace despin::forecast {

const char* response_code_version();

}  // namespace despin::forecast
