//! The committed Pinocchio fixtures (written by `oracle.py fixtures`) against the library.
//! A fixture whose URDF is not in the repository (Talos, read from the test venv) is skipped
//! unless `ORACLE_REQUIRE_ALL` is set, as the test command sets it.

use oracle_tests::fixtures::{MissingUrdf, check_dir, repository_root};

#[test]
fn committed_fixtures_match_pinocchio() {
    let missing = if std::env::var_os("ORACLE_REQUIRE_ALL").is_some() {
        MissingUrdf::Fail
    } else {
        MissingUrdf::Skip
    };
    let root = repository_root();
    let report = check_dir(&root.join("oracle-tests/fixtures"), missing, |request| {
        oracle_tests::evaluate(request, &root).map_err(|e| e.to_string())
    });
    assert!(report.quantities > 0, "nothing was compared");
    assert!(
        report.passed(),
        "{} mismatches:\n{}",
        report.failures.len(),
        report.failures.join("\n")
    );
}
