# Study S7 (thesis Chapter 7): the energy the absorber's damper dissipates, for energy harvesting.
S7 = config["s7"]
S7_SOLVER = solver("rotorabs.studies.s7")
S7_DATA = {k: f"results/s7/s7_{k}.nc" for k in ("energy", "power_map")}
S7_DAMPER_COUNTEREXAMPLE = f"{IDENTIFICATION_DIR}/s7_damper_constant_counterexample.nc"
figure_families("s7", lambda family: S7_DATA, lambda c: c["s7"])
REPORT_CLAIMS["S7"] = "results/tables/claims_s7.csv"
S7_TABLES = [table("rotorabs.studies.s7.claims", REPORT_CLAIMS["S7"], energy_ds="energy",
                   thesis_claims="thesis_claims")]


rule s7_energy:
    """Energy dissipated per cycle and power of the damper, BO-105-type rotor (thesis Eq. 7.1)."""
    input:
        rotor=ROTORS["bo105"],
    output:
        S7_DATA["energy"],
    params:
        function="rotorabs.studies.s7.energy",
        kwargs=plain(S7["energy"]),
        title="S7 energy dissipated per cycle and power, BO-105-type rotor (Eq. 7.1)",
        solver=S7_SOLVER,
    log:
        "results/logs/s7_energy.log",
    benchmark:
        "results/benchmarks/s7_energy.tsv"
    priority: BEFORE_FIGURES
    conda:
        ENV
    script:
        "../scripts/compute_dataset.py"


rule s7_damper_counterexample:
    """Eq. 7.1 under the damper-constant definitions: the thesis' 120 ft-lb only where two are mixed."""
    input:
        rotor=ROTORS["bo105"],
        thesis_claims=THESIS_CLAIMS,
    output:
        S7_DAMPER_COUNTEREXAMPLE,
    params:
        function="rotorabs.studies.identify_s6_s7.damper_constant_alternatives",
        kwargs=plain(S7["energy"]),
        title="S7 energy per cycle under the damper-constant definitions (counter-example)",
        solver=solver("rotorabs.studies.identify_s6_s7"),
    log:
        "results/logs/s7_damper_counterexample.log",
    benchmark:
        "results/benchmarks/s7_damper_counterexample.tsv"
    priority: BEFORE_FIGURES
    conda:
        ENV
    script:
        "../scripts/compute_dataset.py"


rule s7_power_map:
    """Dissipated power over the S2 absorber grid."""
    input:
        rotor=ROTORS["bo105"],
    output:
        S7_DATA["power_map"],
    params:
        function="rotorabs.studies.s7.power_map",
        kwargs=plain(S7["power_map"]),
        title="S7 dissipated power over the S2 absorber grid",
        solver=S7_SOLVER,
    log:
        "results/logs/s7_power_map.log",
    benchmark:
        "results/benchmarks/s7_power_map.tsv"
    priority: BEFORE_FIGURES
    conda:
        ENV
    script:
        "../scripts/compute_dataset.py"


rule s7_tables:
    """The S7 claims: the Chapter-7 energy and power against the S7 energy dataset."""
    input:
        energy=S7_DATA["energy"],
        thesis_claims=THESIS_CLAIMS,
    output:
        table_outputs(S7_TABLES, "S7"),
    params:
        tables=S7_TABLES,
        solver=S7_SOLVER,
    log:
        "results/logs/s7_tables.log",
    benchmark:
        "results/benchmarks/s7_tables.tsv"
    priority: BEFORE_FIGURES
    conda:
        ENV
    script:
        "../scripts/write_tables.py"


S7_TARGETS = [*S7_DATA.values(), *table_files(S7_TABLES), *study_figure_dirs("s7"), S7_DAMPER_COUNTEREXAMPLE]
