// Stands in for the peer adapters that are not built into bench_peers
// (CNDT_BENCH_PEERS off, or a peer's sources missing).
#include "../PeerMaps.h"

namespace cndt::bench {

#ifndef CNDT_HAVE_DUFOMAP
std::unique_ptr<PeerMap> makeDufomap(double, unsigned) { return nullptr; }
#endif
#ifndef CNDT_HAVE_BONXAI
std::unique_ptr<PeerMap> makeBonxai(double) { return nullptr; }
#endif

}  // namespace cndt::bench
