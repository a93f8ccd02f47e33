//! The thin FMI 2.0 Co-Simulation C ABI over `cosim::Slave`. (issue 2; being written)
