//! The `minigl` command's library: the conformance corpus generator, the comparison
//! classes, the harness that runs every case through minigl and Mesa, and the HTML report.

pub mod case;
pub mod compare;
pub mod conformance;
pub mod corpus;
pub mod demos;
pub mod report;
