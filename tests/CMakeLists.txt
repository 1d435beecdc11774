# deal.II-style tests: each NAME.cc or NAME.prm(.in) next to NAME.output.
set(TEST_LIBRARIES rockcut_core)
set(TEST_TARGET rockcut)
# The MPI tests run two ranks each, two tests at a time on two cores: an
# oversubscribed rank waits for the other, so allow twice the default.
set(TEST_TIME_LIMIT 1200)
deal_ii_pickup_tests()
