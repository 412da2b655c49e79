// The one topology: well formed, complete against the IDL and the QoS files, and every text
// made from it (the launch description, the tables of docs/dds.md) equal to its committed copy.
#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <set>
#include <sstream>

#include "topology/topology.hpp"
#include "topology/topology_docs.hpp"

using namespace despin::topology;

namespace {

std::string read(const std::string& relative) {
  std::ifstream f(std::string(DESPIN_SOURCE_DIR) + "/" + relative, std::ios::binary);
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

std::string parse_error(const std::string& text) {
  try {
    parse_topology(text, "t.topology");
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "(no error)";
}

const char* kHint = "; run `build/bin/despin topology write` and commit the result";

}  // namespace

TEST(Topology, TheLaunchDescriptionIsMadeFromIt) {
  EXPECT_EQ(read("deploy/launch/despin-distributed.launch"), launch_file_text()) << kHint;
}

TEST(Topology, TheTablesOfDocsDdsAreMadeFromIt) {
  const std::string doc = read("docs/dds.md");
  EXPECT_EQ(marked_block(doc, "types"), types_table_markdown()) << kHint;
  EXPECT_EQ(marked_block(doc, "profiles"), profiles_table_markdown()) << kHint;
}

TEST(Topology, EveryIdlStructIsATopicAndEveryTopicAnIdlStruct) {
  const std::string idl = read("idl/despin.idl");
  std::set<std::string> structs, topics;
  const std::regex re(R"(struct\s+(\w+)\s*\{)");
  for (auto it = std::sregex_iterator(idl.begin(), idl.end(), re); it != std::sregex_iterator(); ++it)
    structs.insert((*it)[1]);
  for (const auto& t : despin_topology().topic()) topics.insert(t.type());
  EXPECT_EQ(structs, topics);
}

TEST(Topology, EveryProfileIsDefinedForWritersAndReadersInBothFastDdsFiles) {
  for (const char* file : {"deploy/dds/fastdds-loopback.xml", "deploy/dds/fastdds-lan.xml"}) {
    const std::string xml = read(file);
    for (const auto& p : despin_topology().profile()) {
      for (const char* kind : {"data_writer", "data_reader"}) {
        const std::string tag = std::string("<") + kind + " profile_name=\"" + p.name() + "\"";
        EXPECT_NE(xml.find(tag), std::string::npos) << file << " has no " << tag;
      }
    }
  }
}

TEST(Topology, EveryTopicHasAWriterAndAReaderAndEveryServiceALaunchRule) {
  const RunSet all{.closed_loop = true, .recording = true, .console = true};
  for (const auto& t : despin_topology().topic()) {
    EXPECT_FALSE(writers_of(t.type(), all).empty()) << t.type() << " has no writer";
    EXPECT_FALSE(readers_of(t.type(), all).empty()) << t.type() << " has no reader";
  }
  EXPECT_EQ(names(services_to_launch({})), "despin-twin, despin-jitter, despin-optimiser, despin-tracer");
  EXPECT_EQ(names(services_to_launch({.closed_loop = true})),
            "despin-twin, despin-jitter, despin-optimiser, despin-tracer, despin-plant");
  // Who commands the laser and who reports pulses: one writer each in a run.
  EXPECT_EQ(names(writers_of("AimCommand", all)), "despin-optimiser");
  EXPECT_EQ(names(writers_of("PulseResult", all)), "despin-tracer");
  // The run's commands: the supervisor's, and the operator's through the console.
  EXPECT_EQ(names(writers_of("RunControl", all)), "despin, despin-console");
}

TEST(Topology, AMalformedTopologyIsRefusedWithTheReason) {
  const std::string base = "profile { name: \"p\" }\n";
  EXPECT_EQ(parse_error(base + "topic { type: \"A\" name: \"despin_A\" profile: \"q\" }"),
            "t.topology: topic A: profile 'q' is not declared");
  EXPECT_EQ(parse_error(base + "topic { type: \"A\" name: \"despin.A\" profile: \"p\" }"),
            "t.topology: topic name 'despin.A': only [A-Za-z0-9_] (Cyclone DDS 0.10 refuses others)");
  EXPECT_EQ(parse_error(base + "topic { type: \"A\" name: \"a\" profile: \"p\" }\n"
                               "topic { type: \"A\" name: \"b\" profile: \"p\" }"),
            "t.topology: topic type 'A' empty or declared twice");
  EXPECT_EQ(parse_error(base + "process { name: \"x\" launch: ALWAYS vendor: FAST_DDS publishes: \"B\" }"),
            "t.topology: process x: topic type 'B' is not declared");
  EXPECT_EQ(parse_error(base + "process { name: \"x\" vendor: FAST_DDS }"), "t.topology: process x: launch is not set");
  EXPECT_EQ(parse_error("topic { type: }"), "t.topology: line 1:15: Expected string, got: }");
}
