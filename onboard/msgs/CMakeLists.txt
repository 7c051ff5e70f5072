# Plain structs exchanged between stages: every field's comment says unit and frame. Also
# the semantic classes (COCO) the frames, the maps and the planner name: msgs depends on
# common only, so every stage can include it without a cycle.
snbv_module(msgs SOURCES src/coco.cpp PUBLIC_DEPS snbv::common Eigen3::Eigen)
