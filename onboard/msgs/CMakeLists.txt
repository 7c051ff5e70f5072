# Plain structs exchanged between stages: every field's comment says unit and frame.
snbv_module(msgs PUBLIC_DEPS snbv::common snbv::perception Eigen3::Eigen)
