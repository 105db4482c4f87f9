#include "parallel/worker_process.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <stdexcept>
#include <string>
#include <vector>

namespace clm {
namespace {

TEST(WorkerProcess, AnswersEachRequestInOrderAndKeepsItsState) {
  const std::vector<std::string> built_before_the_fork = {"a", "b", "c"};
  int asked = 0;
  WorkerProcess worker([&](const std::string& request) {
    ++asked;  // the child's copy: the parent's stays 0
    return request + built_before_the_fork[std::stoul(request)] + std::to_string(asked);
  });
  ASSERT_TRUE(worker.alive());
  for (const char* r : {"0", "1", "2"}) ASSERT_TRUE(worker.send(r));
  EXPECT_EQ(worker.receive(), std::optional<std::string>("0a1"));
  EXPECT_EQ(worker.receive(), std::optional<std::string>("1b2"));
  EXPECT_EQ(worker.receive(), std::optional<std::string>("2c3"));
  EXPECT_EQ(asked, 0);
}

TEST(WorkerProcess, ALargeReplyArrivesWhole) {
  WorkerProcess worker([](const std::string&) { return std::string(1 << 20, 'x'); });
  ASSERT_TRUE(worker.send("go"));
  const auto reply = worker.receive();
  ASSERT_TRUE(reply.has_value());
  EXPECT_EQ(reply->size(), std::size_t{1} << 20);
}

TEST(WorkerProcess, AChildThatCrashesOrThrowsIsReportedNotFatal) {
  WorkerProcess crashing([](const std::string&) -> std::string { std::abort(); });
  WorkerProcess throwing([](const std::string&) -> std::string { throw std::runtime_error("no"); });
  for (WorkerProcess* w : {&crashing, &throwing}) {
    EXPECT_TRUE(w->send("x"));
    EXPECT_FALSE(w->receive().has_value());
    EXPECT_FALSE(w->alive());
    EXPECT_FALSE(w->send("again"));
  }
}

TEST(WorkerProcess, WaitForAnySkipsWorkersNotAskedAndFindsTheOneAsked) {
  WorkerProcess a([](const std::string& r) { return r; });
  WorkerProcess b([](const std::string& r) { return r + r; });
  ASSERT_TRUE(b.send("hi"));
  EXPECT_EQ(WorkerProcess::wait_for_any({nullptr, &b}), std::optional<std::size_t>(1));
  EXPECT_EQ(b.receive(), std::optional<std::string>("hihi"));
  EXPECT_FALSE(WorkerProcess::wait_for_any({nullptr, nullptr}).has_value());
  ASSERT_TRUE(a.send("x"));
  EXPECT_EQ(WorkerProcess::wait_for_any({&a, nullptr}), std::optional<std::size_t>(0));
  EXPECT_EQ(a.receive(), std::optional<std::string>("x"));
}

}  // namespace
}  // namespace clm
