// A session whose viewer borrows a core (run/core_loan.hpp). Label fast, not threads: the steps
// run on two OpenMP threads, and TSan does not see libgomp's barriers (it reports every OpenMP
// hand-over as a race, as tests/sim/test_overlap.cpp says); ASan and UBSan run it.
#include <gtest/gtest.h>

#include <optional>
#include <vector>

#include "tiny_scene.hpp"
#include "run/session.hpp"

using namespace rbcx;

// While a core is borrowed (rbcx serve's renderer and encoder, run/core_loan.hpp) the session's
// steps run on the threads left, and on all of them again once it is back.
TEST(Session, StepsRunOnTheThreadsABorrowedCoreLeaves) {
  const fixtures::ScratchDir scratch("rbcx_session_loan");
  const std::string scene = fixtures::write_tiny_scene(scratch.path());
  run::CoreLoan loan;
  std::optional<run::CoreLoan::Borrow> core;
  run::SessionOptions o;
  o.frame_every = 0.5;
  o.t_end = 0.5;
  o.threads = 2;
  o.loan = &loan;
  std::vector<int> threads;  // of each step, in order
  o.after_step = [&](const sim::Simulation& sim) {
    threads.push_back(sim.visit_lattice([](const auto& l) { return l.threads(); }));
    if (threads.size() == 10) core.emplace(loan);  // steps 11 to 30 run beside the borrower
    if (threads.size() == 30) core.reset();
  };
  run::Session s(scene, {}, o);
  s.start();
  run::Frame f;
  while (s.next(f)) ASSERT_TRUE(f.error.empty()) << f.error;
  ASSERT_GT(threads.size(), 40u);
  for (std::size_t k = 0; k < threads.size(); ++k) EXPECT_EQ(threads[k], k >= 10 && k < 30 ? 1 : 2) << "step " << k;
  EXPECT_EQ(loan.lent(), 0);
}
