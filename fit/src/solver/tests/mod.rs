//! Tests of the solver that cross modules: QR against SVD, scoring against refits,
//! regularization flags, weights, and the greedy search end to end.

mod block_powers_tests;
mod greedy_search_tests;
mod incremental_qr_tests;
mod scoring_tests;
mod synthetic;
mod timing;
mod weighted_least_squares_tests;
