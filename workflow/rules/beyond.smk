# Beyond the thesis: new studies of the questions its Section 7.2 leaves open, under results/beyond/, with
# their findings tables and figures in the report chapter "Beyond the thesis".
BEYOND = config["beyond"]
BEYOND_DATA = {"hammond": "results/beyond/hammond_stability.nc",
               "design": "results/beyond/absorber_design.nc",
               "design_fronts": "results/beyond/absorber_design_fronts.nc",
               "design_problems": "results/beyond/absorber_design_problems.nc",
               "ground_resonance_design": "results/beyond/ground_resonance_design.nc",
               "elastic_design": "results/beyond/elastic_design.nc",
               "response_design": "results/beyond/response_design.nc",
               "response_front": "results/beyond/response_design_front.nc",
               "failures": "results/beyond/failed_absorber_stability.nc",
               "spread": "results/beyond/absorber_spread.nc",
               "articulated_map": "results/beyond/articulated_absorber_map.nc",
               "articulated_minimum_mass": "results/beyond/articulated_absorber_minimum_mass.nc",
               "spinup": "results/beyond/spinup.nc",
               "vibration": "results/beyond/vibration_tuning.nc",
               "harvesting_load": "results/beyond/harvesting_load.nc",
               "harvesting_flight": "results/beyond/harvesting_flight.nc"}
BEYOND_FIGURE_DATA = {
    "beyond_hammond": {"hammond": BEYOND_DATA["hammond"]},
    "beyond_design": {"design": BEYOND_DATA["design"], "fronts": BEYOND_DATA["design_fronts"]},
    "beyond_ground_resonance_design": {"ground_resonance": BEYOND_DATA["ground_resonance_design"]},
    "beyond_elastic_design": {"elastic_design": BEYOND_DATA["elastic_design"]},
    "beyond_response_design": {"response_design": BEYOND_DATA["response_design"],
                               "response_front": BEYOND_DATA["response_front"]},
    "beyond_failures": {"failures": BEYOND_DATA["failures"], "spread": BEYOND_DATA["spread"]},
    "beyond_articulated": {"map": BEYOND_DATA["articulated_map"],
                           "minimum_mass": BEYOND_DATA["articulated_minimum_mass"]},
    "beyond_harvesting": {"load": BEYOND_DATA["harvesting_load"], "flight": BEYOND_DATA["harvesting_flight"]},
    "beyond_vibration": {"vibration": BEYOND_DATA["vibration"]},
    "beyond_spinup": {"spinup": BEYOND_DATA["spinup"]},
}
figure_families("beyond", BEYOND_FIGURE_DATA.get, lambda c: c["beyond"])
BEYOND_TABLES = [
    report_table("beyond-hammond-findings", "beyond_hammond_findings",
                 "Beyond the thesis: Hammond (1974) rotor, where it is unstable with all lag dampers and with one "
                 "inoperative (Floquet), the smeared-damper approximation and the Floquet-Hill agreement",
                 BEYOND_DATA["hammond"], "rotorabs.studies.beyond_hammond.findings", ds="hammond"),
    report_table("beyond-design-findings", "beyond_design_findings",
                 "Beyond the thesis: the absorber that maximises the smaller modal damping ratio under a 1/rev "
                 "stroke limit of 0.02 R per degree of lag (S2 rigid blade), against the best thesis design",
                 f"{BEYOND_DATA['design']}, {BEYOND_DATA['design_fronts']}",
                 "rotorabs.studies.beyond_design.findings", reference="design", fronts="design_fronts"),
    report_table("beyond-design-problems-findings", "beyond_design_problems_findings",
                 "Beyond the thesis: the absorber design problems named in config (beyond.design.named) on the S2 "
                 "rigid blade, each optimum checked by the plain S2 analysis, against the best thesis design",
                 BEYOND_DATA["design_problems"], "rotorabs.studies.beyond_design.named_design_findings",
                 ds="design_problems"),
    report_table("beyond-ground-resonance-design-findings", "beyond_ground_resonance_design_findings",
                 "Beyond the thesis: the absorber that maximises the ground-resonance margin (smallest decay rate over "
                 "the lag/roll coalescence window, S3 AFDD rotor-body model) under absorber mass limits, against the "
                 "best Table 3-5 case of no more mass",
                 BEYOND_DATA["ground_resonance_design"], "rotorabs.studies.beyond_ground_resonance_design.findings",
                 ds="ground_resonance_design"),
    report_table("beyond-elastic-design-findings", "beyond_elastic_design_findings",
                 "Beyond the thesis: the absorber that maximises the lag damping of the elastic BO-105-type blade (S5, "
                 "6 elements) under absorber mass limits, against the best Table 5-3 elastic case of no more mass",
                 BEYOND_DATA["elastic_design"], "rotorabs.studies.beyond_elastic_design.findings", ds="elastic_design"),
    report_table("beyond-response-design-findings", "beyond_response_design_findings",
                 "Beyond the thesis: the absorber that minimises the 4/rev hub loads of the elastic BO-105-type blade "
                 "in forward flight (S5 aeroelastic response at the baseline trim, mu = 0.35) with enough lag damping "
                 "and a stroke within the static offset, against the best Table 5-3 case meeting the same limits",
                 BEYOND_DATA["response_design"], "rotorabs.studies.beyond_response_design.findings",
                 ds="response_design"),
    report_table("beyond-response-front-findings", "beyond_response_front_findings",
                 "Beyond the thesis: the front of lag damping against the 4/rev hub loads of the elastic BO-105-type "
                 "blade in forward flight, every absorber variable free (the most lag damping within each hub load "
                 "limit, stroke within the static offset), against the best Table 5-3 case within the same limits",
                 BEYOND_DATA["response_front"], "rotorabs.studies.beyond_response_design.front_findings",
                 ds="response_front"),
    report_table("beyond-failures-findings", "beyond_failures_findings",
                 "Beyond the thesis: the AFDD rotor with one failed absorber (which failures bring ground resonance "
                 "back, by how much, where; the 1/rev imbalance) and with a manufacturing spread of the absorbers",
                 f"{BEYOND_DATA['failures']}, {BEYOND_DATA['spread']}", "rotorabs.studies.beyond_failures.findings",
                 failed="failures", spread="spread"),
    report_table("beyond-articulated-findings", "beyond_articulated_findings",
                 "Beyond the thesis: can radial absorbers replace the lag dampers of Hammond's articulated rotor? The "
                 "margins, the smallest stabilising absorber mass, its static offset and stroke",
                 f"{BEYOND_DATA['articulated_map']}, {BEYOND_DATA['articulated_minimum_mass']}",
                 "rotorabs.studies.beyond_articulated.findings", absorber_map="articulated_map",
                 minimum_mass="articulated_minimum_mass"),
    report_table("beyond-spinup-findings", "beyond_spinup_findings",
                 "Beyond the thesis: spin-up and run-down through ground resonance with absorber stops, the peak hub "
                 "displacement and stroke vs the ramp time, and whether the absorbers hit their stops",
                 BEYOND_DATA["spinup"], "rotorabs.studies.beyond_spinup.findings", ds="spinup"),
    report_table("beyond-vibration-findings", "beyond_vibration_findings",
                 "Beyond the thesis: can one absorber reduce the 4/rev hub loads and keep enough lag damping? Tuning "
                 "between the lag frequency and 1/rev on the S5 blade, the loads and the damping it costs",
                 BEYOND_DATA["vibration"], "rotorabs.studies.beyond_vibration.findings", ds="vibration"),
    report_table("beyond-harvesting-findings", "beyond_harvesting_findings",
                 "Beyond the thesis: an electromagnetic transducer in place of the damper, the loads for the design's "
                 "damping and for maximum power, and the power harvested in forward flight against the thesis' 1 kW",
                 f"{BEYOND_DATA['harvesting_load']}, {BEYOND_DATA['harvesting_flight']}, {S7_DATA['energy']}",
                 "rotorabs.studies.beyond_harvesting.findings", damping="harvesting_load",
                 flight="harvesting_flight", s7_energy="s7_energy"),
]
BEYOND_SOLVER = solver("rotorabs.studies.beyond_hammond", "rotorabs.studies.beyond_design",
                       "rotorabs.studies.beyond_ground_resonance_design", "rotorabs.studies.beyond_elastic_design",
                       "rotorabs.studies.beyond_response_design",
                       "rotorabs.studies.beyond_failures",
                       "rotorabs.studies.beyond_articulated", "rotorabs.studies.beyond_vibration",
                       "rotorabs.studies.beyond_spinup",
                       "rotorabs.studies.beyond_harvesting")


rule beyond_response_design:
    """The S5 absorber with the least 4/rev hub loads in forward flight under lag-damping and stroke limits."""
    input:
        trim=S5R_DATA["bo105_trim"],
        rotor=ROTORS["bo105"],
    output:
        BEYOND_DATA["response_design"],
    params:
        function="rotorabs.studies.beyond_response_design.response_design",
        kwargs=plain(BEYOND["design"]["response"]),
        title="Beyond the thesis: absorber design on the S5 aeroelastic response, the least 4/rev hub loads in "
              "forward flight with enough lag damping and a bounded stroke (BO-105-type blade)",
        solver=solver("rotorabs.studies.beyond_response_design"),
    log:
        "results/logs/beyond_response_design.log",
    benchmark:
        "results/benchmarks/beyond_response_design.tsv"
    priority: BEFORE_FIGURES
    conda:
        ENV
    script:
        "../scripts/compute_dataset.py"


rule beyond_response_front:
    """The S5 front of lag damping against the 4/rev hub loads in forward flight, every absorber variable free."""
    input:
        trim=S5R_DATA["bo105_trim"],
        rotor=ROTORS["bo105"],
    output:
        BEYOND_DATA["response_front"],
    params:
        function="rotorabs.studies.beyond_response_design.response_front",
        kwargs=plain({**BEYOND["design"]["response_front"],
                      **{k: BEYOND["design"]["response"][k] for k in ("bounds", "n_psi")}}),
        title="Beyond the thesis: the front of lag damping against the 4/rev hub loads on the S5 aeroelastic "
              "response, every absorber variable free (BO-105-type blade)",
        solver=solver("rotorabs.studies.beyond_response_design"),
    log:
        "results/logs/beyond_response_front.log",
    benchmark:
        "results/benchmarks/beyond_response_front.tsv"
    priority: BEFORE_FIGURES
    conda:
        ENV
    script:
        "../scripts/compute_dataset.py"


rule beyond_hammond_stability:
    """Hammond (1974) rotor on an anisotropic support: Floquet stability, all lag dampers and one inoperative."""
    output:
        BEYOND_DATA["hammond"],
    params:
        function="rotorabs.studies.beyond_hammond.hammond_stability",
        kwargs=plain(BEYOND["hammond"]),
        title="Beyond the thesis: stability of Hammond's (1974) articulated rotor, all lag dampers and one inoperative",
        solver=solver("rotorabs.studies.beyond_hammond"),
    log:
        "results/logs/beyond_hammond_stability.log",
    benchmark:
        "results/benchmarks/beyond_hammond_stability.tsv"
    priority: BEFORE_FIGURES
    conda:
        ENV
    script:
        "../scripts/compute_dataset.py"


rule beyond_absorber_design:
    """The S2 absorber with the largest smaller-mode damping under a 1/rev stroke limit, and the best thesis design."""
    input:
        thesis_claims=THESIS_CLAIMS,
    output:
        BEYOND_DATA["design"],
    params:
        function="rotorabs.studies.beyond_design.reference_design",
        kwargs=plain(BEYOND["design"]["reference"]),
        title="Beyond the thesis: absorber design maximising the smaller modal damping ratio under a stroke limit "
              "(rigid blade S2 model)",
        solver=solver("rotorabs.studies.beyond_design"),
    log:
        "results/logs/beyond_absorber_design.log",
    benchmark:
        "results/benchmarks/beyond_absorber_design.tsv"
    priority: BEFORE_FIGURES
    conda:
        ENV
    script:
        "../scripts/compute_dataset.py"


rule beyond_design_fronts:
    """Pareto fronts of the smaller modal damping ratio against the absorber stroke and mass, thesis designs placed."""
    input:
        thesis_claims=THESIS_CLAIMS,
    output:
        BEYOND_DATA["design_fronts"],
    params:
        function="rotorabs.studies.beyond_design.pareto_fronts",
        kwargs=plain(BEYOND["design"]["fronts"]),
        title="Beyond the thesis: Pareto fronts of absorber lag damping against stroke and mass (rigid blade S2 model)",
        solver=solver("rotorabs.studies.beyond_design"),
    log:
        "results/logs/beyond_design_fronts.log",
    benchmark:
        "results/benchmarks/beyond_design_fronts.tsv"
    priority: BEFORE_FIGURES
    conda:
        ENV
    script:
        "../scripts/compute_dataset.py"


rule beyond_design_problems:
    """The absorber design problems named in config on the S2 vocabulary, each checked by the plain S2 analysis."""
    input:
        thesis_claims=THESIS_CLAIMS,
    output:
        BEYOND_DATA["design_problems"],
    params:
        function="rotorabs.studies.beyond_design.named_designs",
        kwargs=plain(BEYOND["design"]["named"]),
        title="Beyond the thesis: absorber design problems named in config (S2 rigid blade with radial absorber)",
        solver=solver("rotorabs.studies.beyond_design"),
    log:
        "results/logs/beyond_design_problems.log",
    benchmark:
        "results/benchmarks/beyond_design_problems.tsv"
    priority: BEFORE_FIGURES
    conda:
        ENV
    script:
        "../scripts/compute_dataset.py"


rule beyond_ground_resonance_design:
    """The S3 absorber with the largest ground-resonance margin per mass limit, checked with one absorber failed."""
    input:
        rotor=ROTORS["afdd"],
    output:
        BEYOND_DATA["ground_resonance_design"],
    params:
        function="rotorabs.studies.beyond_ground_resonance_design.ground_resonance_design",
        kwargs=plain({**BEYOND["design"]["ground_resonance"], "thesis_cases": S3["grid"],
                      **{k: S3[k] for k in ("tuning_rpm", "label_rpm")},
                      "stop_position": BEYOND["failures"]["stability"]["stop_position"]}),
        title="Beyond the thesis: absorber design maximising the ground-resonance margin under absorber mass "
              "limits (S3 rotor-body model, AFDD rotor)",
        solver=solver("rotorabs.studies.beyond_ground_resonance_design"),
    log:
        "results/logs/beyond_ground_resonance_design.log",
    benchmark:
        "results/benchmarks/beyond_ground_resonance_design.tsv"
    priority: BEFORE_FIGURES
    conda:
        ENV
    script:
        "../scripts/compute_dataset.py"


rule beyond_elastic_design:
    """The absorber with the largest lag damping of the elastic S5 blade per absorber-mass limit, Table 5-3 placed."""
    input:
        rotor=ROTORS["bo105"],
    output:
        BEYOND_DATA["elastic_design"],
    params:
        function="rotorabs.studies.beyond_elastic_design.elastic_design",
        kwargs=plain({**BEYOND["design"]["elastic"],
                      "thesis_cases": {k: S5["table_5_3_elastic"][k] for k in ("a", "zeta_a", "alpha_m")}}),
        title="Beyond the thesis: absorber design maximising the lag damping of the elastic blade under absorber "
              "mass limits (S5 finite-element blade, BO-105-type rotor)",
        solver=solver("rotorabs.studies.beyond_elastic_design"),
    log:
        "results/logs/beyond_elastic_design.log",
    benchmark:
        "results/benchmarks/beyond_elastic_design.tsv"
    priority: BEFORE_FIGURES
    conda:
        ENV
    script:
        "../scripts/compute_dataset.py"


rule beyond_failed_absorbers:
    """The AFDD rotor with one failed absorber (spring, damper, jammed, lost): stability over the RPM sweep."""
    input:
        rotor=ROTORS["afdd"],
    output:
        BEYOND_DATA["failures"],
    params:
        function="rotorabs.studies.beyond_failures.failure_stability",
        kwargs=plain(BEYOND["failures"]["stability"]),
        title="Beyond the thesis: AFDD rotor with one failed absorber, Floquet stability over rotor speed and the "
              "1/rev imbalance",
        solver=solver("rotorabs.studies.beyond_failures"),
    log:
        "results/logs/beyond_failed_absorbers.log",
    benchmark:
        "results/benchmarks/beyond_failed_absorbers.tsv"
    priority: BEFORE_FIGURES
    conda:
        ENV
    script:
        "../scripts/compute_dataset.py"


rule beyond_absorber_spread:
    """Monte Carlo over a per-blade spread of absorber tuning and damping: probability the rotor is unstable."""
    input:
        rotor=ROTORS["afdd"],
    output:
        BEYOND_DATA["spread"],
    params:
        function="rotorabs.studies.beyond_failures.manufacturing_spread",
        kwargs=plain(BEYOND["failures"]["spread"]),
        title="Beyond the thesis: AFDD rotor with a manufacturing spread of the absorbers' tuning and damping, "
              "probability of ground resonance",
        solver=solver("rotorabs.studies.beyond_failures"),
    log:
        "results/logs/beyond_absorber_spread.log",
    benchmark:
        "results/benchmarks/beyond_absorber_spread.tsv"
    priority: BEFORE_FIGURES
    conda:
        ENV
    script:
        "../scripts/compute_dataset.py"


rule beyond_articulated_map:
    """Hammond's rotor with radial absorbers instead of lag dampers: the margin over absorber mass and station."""
    output:
        BEYOND_DATA["articulated_map"],
    params:
        function="rotorabs.studies.beyond_articulated.absorber_map",
        kwargs=plain(BEYOND["articulated"]["map"]),
        title="Beyond the thesis: Hammond's articulated rotor with radial absorbers instead of lag dampers, "
              "ground-resonance margin over absorber mass and station",
        solver=solver("rotorabs.studies.beyond_articulated"),
    log:
        "results/logs/beyond_articulated_map.log",
    benchmark:
        "results/benchmarks/beyond_articulated_map.tsv"
    priority: BEFORE_FIGURES
    conda:
        ENV
    script:
        "../scripts/compute_dataset.py"


rule beyond_articulated_minimum_mass:
    """The smallest radial-absorber mass that keeps Hammond's rotor stable without lag dampers, if any."""
    output:
        BEYOND_DATA["articulated_minimum_mass"],
    params:
        function="rotorabs.studies.beyond_articulated.minimum_mass",
        kwargs=plain(BEYOND["articulated"]["minimum_mass"]),
        title="Beyond the thesis: the smallest radial-absorber mass that stabilises Hammond's rotor without lag "
              "dampers, with its station, damping, tuning, static offset and stroke",
        solver=solver("rotorabs.studies.beyond_articulated"),
    log:
        "results/logs/beyond_articulated_minimum_mass.log",
    benchmark:
        "results/benchmarks/beyond_articulated_minimum_mass.tsv"
    priority: BEFORE_FIGURES
    conda:
        ENV
    script:
        "../scripts/compute_dataset.py"


rule beyond_spinup:
    """Spin-up and run-down of Hammond's rotor with absorbers through its ground-resonance band, with stops."""
    output:
        BEYOND_DATA["spinup"],
    params:
        function="rotorabs.studies.beyond_spinup.spinup_study",
        kwargs=plain(BEYOND["spinup"]),
        title="Beyond the thesis: spin-up and run-down through ground resonance with absorber stops (Hammond rotor)",
        solver=solver("rotorabs.studies.beyond_spinup"),
    log:
        "results/logs/beyond_spinup.log",
    benchmark:
        "results/benchmarks/beyond_spinup.tsv"
    priority: BEFORE_FIGURES
    conda:
        ENV
    script:
        "../scripts/compute_dataset.py"


rule beyond_vibration_tuning:
    """The S5 blade's 4/rev hub loads and lag damping vs the absorber tuning between the lag frequency and 1/rev."""
    input:
        trim=S5R_DATA["bo105_trim"],
        rotor=ROTORS["bo105"],
    output:
        BEYOND_DATA["vibration"],
    params:
        function="rotorabs.studies.beyond_vibration.vibration_sweep",
        kwargs=plain(BEYOND["vibration"]),
        title="Beyond the thesis: absorber tuning for vibration reduction, 4/rev hub loads and lag damping (S5 "
              "BO-105-type blade)",
        solver=solver("rotorabs.studies.beyond_vibration"),
    log:
        "results/logs/beyond_vibration_tuning.log",
    benchmark:
        "results/benchmarks/beyond_vibration_tuning.tsv"
    priority: BEFORE_FIGURES
    conda:
        ENV
    script:
        "../scripts/compute_dataset.py"


rule beyond_harvesting_load:
    """An electromagnetic transducer as the absorber's damper: lag damping and harvested power vs the load."""
    input:
        rotor=ROTORS["bo105"],
    output:
        BEYOND_DATA["harvesting_load"],
    params:
        function="rotorabs.studies.beyond_harvesting.damping_sweep",
        kwargs=plain(BEYOND["harvesting"]["damping_sweep"]),
        title="Beyond the thesis: electromagnetic transducer in place of the damper, lag damping and harvested "
              "power over the load resistance",
        solver=solver("rotorabs.studies.beyond_harvesting"),
    log:
        "results/logs/beyond_harvesting_load.log",
    benchmark:
        "results/benchmarks/beyond_harvesting_load.tsv"
    priority: BEFORE_FIGURES
    conda:
        ENV
    script:
        "../scripts/compute_dataset.py"


rule beyond_harvesting_flight:
    """Power the transducer would harvest from the S5 forward-flight absorber motion of each BO-105 case."""
    input:
        sweep=S5R_DATA["bo105_sweep"],
        rotor=ROTORS["bo105"],
    output:
        BEYOND_DATA["harvesting_flight"],
    params:
        function="rotorabs.studies.beyond_harvesting.flight_power",
        kwargs=plain(BEYOND["harvesting"]["flight"]),
        title="Beyond the thesis: power harvested by an electromagnetic transducer in forward flight (S5 response)",
        solver=solver("rotorabs.studies.beyond_harvesting"),
    log:
        "results/logs/beyond_harvesting_flight.log",
    benchmark:
        "results/benchmarks/beyond_harvesting_flight.tsv"
    priority: BEFORE_FIGURES
    conda:
        ENV
    script:
        "../scripts/compute_dataset.py"


rule beyond_tables:
    """The findings of the studies beyond the thesis, as CSV and Markdown tables for the report."""
    input:
        hammond=BEYOND_DATA["hammond"],
        design=BEYOND_DATA["design"],
        design_fronts=BEYOND_DATA["design_fronts"],
        design_problems=BEYOND_DATA["design_problems"],
        ground_resonance_design=BEYOND_DATA["ground_resonance_design"],
        elastic_design=BEYOND_DATA["elastic_design"],
        response_design=BEYOND_DATA["response_design"],
        response_front=BEYOND_DATA["response_front"],
        failures=BEYOND_DATA["failures"],
        spread=BEYOND_DATA["spread"],
        articulated_map=BEYOND_DATA["articulated_map"],
        articulated_minimum_mass=BEYOND_DATA["articulated_minimum_mass"],
        vibration=BEYOND_DATA["vibration"],
        spinup=BEYOND_DATA["spinup"],
        harvesting_load=BEYOND_DATA["harvesting_load"],
        harvesting_flight=BEYOND_DATA["harvesting_flight"],
        s7_energy=S7_DATA["energy"],
    output:
        table_outputs(BEYOND_TABLES, "Beyond the thesis"),
    params:
        tables=BEYOND_TABLES,
        solver=BEYOND_SOLVER,
    log:
        "results/logs/beyond_tables.log",
    benchmark:
        "results/benchmarks/beyond_tables.tsv"
    priority: BEFORE_FIGURES
    conda:
        ENV
    script:
        "../scripts/write_tables.py"


BEYOND_TARGETS = [*BEYOND_DATA.values(), *table_files(BEYOND_TABLES), *study_figure_dirs("beyond")]
