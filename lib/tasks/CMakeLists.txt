# skill::tasks — peg-ring and wiping: BT leaf nodes, policies, metrics. Composes dmp, bt, bls, sim.
skill_add_library(NAME tasks DEPS skill::common skill::dmp skill::bt skill::bls skill::sim PRIVATE_DEPS ZLIB::ZLIB)
