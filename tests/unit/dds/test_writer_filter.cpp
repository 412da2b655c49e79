// Reader::accept_writers_from: a sample is marked as from an accepted writer only when its
// writer's participant has one of the names (learnt from discovery) and is the first live
// writer of that name; a second writer of the same name and a writer of another name are not.
#include <gtest/gtest.h>

#include <chrono>
#include <memory>
#include <string>
#include <thread>

#include "dds/participant.hpp"
#include "dds/reader.hpp"
#include "dds/writer.hpp"

namespace despin::dds {
namespace {

using namespace std::chrono_literals;

ParticipantOptions named(const std::string& name) {
  ParticipantOptions o;
  o.profile_file = std::string(DESPIN_SOURCE_DIR) + "/deploy/dds/fastdds-loopback.xml";
  o.name = name;
  return o;
}

// Writes one PulseResult with `seq` from `w` and returns whether the reader marked it accepted.
bool accepted(Writer<despin::PulseResult>& w, Reader<despin::PulseResult>& r, uint64_t seq) {
  despin::PulseResult p;
  p.seq(seq);
  w.write(p);
  auto got = r.take(5s);
  EXPECT_TRUE(got.has_value()) << "seq " << seq << " not received";
  if (!got) return false;
  EXPECT_EQ(got->seq(), seq);
  return r.last_from_accepted_writer();
}

TEST(WriterFilter, OnlyTheFirstLiveWriterOfANamedPublisher) {
  Participant reader_side(named("despin-twin"));
  Reader<despin::PulseResult> reader(reader_side);
  reader.accept_writers_from({"despin-tracer"});

  Participant tracer(named("despin-tracer"));
  auto real = std::make_unique<Writer<despin::PulseResult>>(tracer);
  ASSERT_TRUE(real->wait_for_readers(1, 10s));
  ASSERT_TRUE(reader.wait_for_writers(1, 10s));
  EXPECT_TRUE(accepted(*real, reader, 1));
  EXPECT_EQ(reader.last_writer_name(), "despin-tracer");

  Participant stranger(named("despin-injector"));
  Writer<despin::PulseResult> forged(stranger);
  ASSERT_TRUE(forged.wait_for_readers(1, 10s));
  EXPECT_FALSE(accepted(forged, reader, 2));
  EXPECT_EQ(reader.last_writer_name(), "despin-injector");

  Participant impostor(named("despin-tracer"));  // the same name, matched second
  auto second = std::make_unique<Writer<despin::PulseResult>>(impostor);
  ASSERT_TRUE(second->wait_for_readers(1, 10s));
  ASSERT_TRUE(reader.wait_for_writers(3, 10s));
  EXPECT_FALSE(accepted(*second, reader, 3));
  EXPECT_TRUE(accepted(*real, reader, 4));

  // The first one goes (a restarted tracer): the next live writer of the name takes over.
  real.reset();
  const auto deadline = std::chrono::steady_clock::now() + 10s;
  while (reader.status().matched_writers > 2 && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(10ms);
  ASSERT_EQ(reader.status().matched_writers, 2);
  EXPECT_TRUE(accepted(*second, reader, 5));
}

}  // namespace
}  // namespace despin::dds
