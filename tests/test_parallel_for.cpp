// The parallel loop: every index runs once, on the caller and its helper threads, and errors
// come back to the caller.
#include "core/common/parallel_for.h"

#include <QtTest>

#include <atomic>
#include <stdexcept>
#include <thread>
#include <vector>

using namespace spheremorph::core;

class TestParallelFor : public QObject {
  Q_OBJECT

private slots:
  void everyIndexRunsOnce() {
    for (int threads : {1, 2, 5}) {
      std::vector<std::atomic<int>> runs(1000);
      std::vector<std::thread::id> ids(1000);
      std::atomic<int> badWorker{0};
      parallelFor(1000, threads, [&](int i, int worker) {
        ++runs[i];
        ids[i] = std::this_thread::get_id();
        if (worker < 0 || worker >= threads) ++badWorker;
      });
      QCOMPARE(badWorker.load(), 0);
      for (const auto& r : runs) QCOMPARE(r.load(), 1);
      // Worker 0 is the calling thread: with one thread every index runs here.
      if (threads == 1)
        for (const auto& id : ids) QCOMPARE(id, std::this_thread::get_id());
    }
    int ran = 0;
    parallelFor(0, 2, [&](int, int) { ++ran; });
    QCOMPARE(ran, 0);
    QVERIFY(parallelThreads() >= 1);
    QCOMPARE(parallelThreads(1), 1);
  }

  void onlyTheCallerIsWorkerZero() {
    std::atomic<int> wrongThread{0};
    const auto caller = std::this_thread::get_id();
    parallelFor(200, 3, [&](int, int worker) {
      if ((worker == 0) != (std::this_thread::get_id() == caller)) ++wrongThread;
    });
    QCOMPARE(wrongThread.load(), 0);
  }

  void theFirstErrorIsRethrownAfterTheJoin() {
    std::atomic<int> running{0};
    bool caught = false;
    try {
      parallelFor(100, 2, [&](int i, int) {
        ++running;
        if (i == 10) throw std::runtime_error("index 10 failed");
        --running;
      });
    } catch (const std::runtime_error& e) {
      caught = QString(e.what()) == "index 10 failed";
    }
    QVERIFY(caught);
    // Every thread has stopped by the time the error arrives: only the failed body is "running".
    QCOMPARE(running.load(), 1);
  }
};

QTEST_APPLESS_MAIN(TestParallelFor)
#include "test_parallel_for.moc"
