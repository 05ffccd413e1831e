// Long work off the window's thread (src/ui/background_work.h): the job's Action comes back only
// once it is done, its exception comes back as an Action that rethrows, one job runs at a time,
// and its progress is readable while it runs.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <stdexcept>
#include <thread>

#include "dffd/error.h"
#include "ui/background_work.h"
#include "support/rig_fixtures.h"
#include "ui/workspace.h"

namespace handrig::ui {
namespace {

/// Polls take_finished() until the job is done (at most 10 s).
std::optional<Action> wait_finished(BackgroundWork& work) {
  for (int k = 0; k < 1000; ++k) {
    if (auto finished = work.take_finished()) return finished;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return std::nullopt;
}

TEST(BackgroundWork, TheJobsActionComesBackWhenItIsDoneAndNotBefore) {
  BackgroundWork work;
  std::atomic<bool> release{false};
  int applied = 0;
  work.start("count", [&](WorkProgress& progress) -> Action {
    progress.set("waiting", 0.5);
    while (!release) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    return [&applied](Workspace&) { ++applied; };
  });
  EXPECT_TRUE(work.busy());
  EXPECT_EQ(work.title(), "count");
  for (int k = 0; k < 100 && work.progress().stage != "waiting"; ++k) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  EXPECT_EQ(work.progress().stage, "waiting");
  EXPECT_EQ(work.progress().fraction, 0.5);
  EXPECT_FALSE(work.take_finished()) << "the job has not returned yet";
  EXPECT_THROW(work.start("second", [](WorkProgress&) -> Action { return nullptr; }), InputError);
  release = true;
  std::optional<Action> finished = wait_finished(work);
  ASSERT_TRUE(finished);
  EXPECT_FALSE(work.busy());
  Workspace workspace = Workspace::open(testing::kFingerRig);
  (*finished)(workspace);
  EXPECT_EQ(applied, 1);
  EXPECT_FALSE(work.take_finished()) << "a job's result comes back once";
}

TEST(BackgroundWork, AJobsExceptionComesBackAsAnActionThatRethrowsIt) {
  BackgroundWork work;
  work.start("fail", [](WorkProgress&) -> Action { throw InputError("mesh.obj: line 3: bad face"); });
  std::optional<Action> finished = wait_finished(work);
  ASSERT_TRUE(finished);
  Workspace workspace = Workspace::open(testing::kFingerRig);
  try {
    (*finished)(workspace);
    ADD_FAILURE() << "no exception";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "mesh.obj: line 3: bad face");
  }
  work.start("again", [](WorkProgress&) -> Action { return nullptr; });  // free for the next job
  EXPECT_TRUE(wait_finished(work));
}

TEST(BackgroundWork, DestroyingItWaitsForTheRunningJob) {
  std::atomic<bool> ran{false};
  {
    BackgroundWork work;
    work.start("slow", [&](WorkProgress&) -> Action {
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
      ran = true;
      return nullptr;
    });
  }
  EXPECT_TRUE(ran);
}

}  // namespace
}  // namespace handrig::ui
