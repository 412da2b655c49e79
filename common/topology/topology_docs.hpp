// Texts made from the topology, never written by hand: the launch description
// deploy/launch/despin-distributed.launch and the two tables of docs/dds.md (between the
// markers <!-- topology:NAME --> and <!-- /topology:NAME -->). `despin topology` prints or
// rewrites them; the topology unit test fails when a committed copy differs.
#pragma once

#include <string>

namespace despin::topology {

std::string launch_file_text();
std::string types_table_markdown();   // marker "types": type, key, written by, read by, content
std::string profiles_table_markdown(); // marker "profiles": profile, QoS, topics, why

// Replaces the block between the markers of `name` in `document` by `block`; throws when the
// markers are missing.
std::string replace_marked_block(const std::string& document, const std::string& name, const std::string& block);
// The block between the markers (without them); throws when they are missing.
std::string marked_block(const std::string& document, const std::string& name);

}  // namespace despin::topology
