# skill::bt — behavior-tree engine that reads BehaviorTree.CPP v4 XML.
skill_add_library(NAME bt DEPS skill::common Eigen3::Eigen PRIVATE_DEPS tinyxml2::tinyxml2)
