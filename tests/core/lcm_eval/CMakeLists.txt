surround_test(lcm_eval_test
  SOURCES manoeuvre_test.cpp evaluation_test.cpp
  DEPS surround::lcm_eval)
