# Multiple-model fault classifier; may use the plant to trim and linearize its models.
b747_library(b747_fdi fdi)
target_link_libraries(b747_fdi PUBLIC Eigen3::Eigen b747_aircraft)
