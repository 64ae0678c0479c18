# rotorabs: the thesis' study matrix as cached Snakemake jobs.
#   snakemake --cores 2                                  full reproduction (config/config.yaml)
#   snakemake --cores 2 --configfile config/test.yaml    coarse grids, merged onto the default
#   snakemake --list-rules                               every rule with what it does

from snakemake.utils import min_version

min_version("8.20")


# The default study matrix (beside this file, whatever the working directory). Snakemake merges every
# --configfile given on the command line onto it (mappings key by key, lists replaced), so an
# overlay states only what it changes.
configfile: f"{workflow.basedir}/config/config.yaml"


# snakemake --report report.zip: this description, the figures by thesis chapter and the tables by study
report: "workflow/report/workflow.rst"


include: "workflow/rules/common.smk"
include: "workflow/rules/s2.smk"
include: "workflow/rules/s3.smk"
include: "workflow/rules/s4.smk"
include: "workflow/rules/s5.smk"
include: "workflow/rules/s5_response.smk"
include: "workflow/rules/se.smk"
include: "workflow/rules/s6.smk"
include: "workflow/rules/s7.smk"
include: "workflow/rules/beyond.smk"


THESIS_TARGETS = [*S2_TARGETS, *S3_TARGETS, *S4_TARGETS, *S5_TARGETS, *SE_TARGETS, *S6_TARGETS, *S7_TARGETS]
STUDY_TARGETS = [*THESIS_TARGETS, *BEYOND_TARGETS]


include: "workflow/rules/figures.smk"


# The reconciled scenario (config scenarios.reconciled, config/scenarios/reconciled.yaml): the thesis
# studies again under the identified inputs, as a module of the same rule files whose results/<study>/...
# paths become results/reconciled/<study>/...; its rules are named reconciled_<rule>. Only the studies
# whose configuration the scenario changes are requested (SCENARIO_TARGETS); the others' claims are the
# stated run's. The identification rules are not rerun: their datasets (results/identification/) are
# what the scenario's inputs come from, whatever the scenario.
if "reconciled" in SCENARIOS:

    module reconciled:
        snakefile:
            "workflow/scenario.smk"
        config:
            SCENARIOS["reconciled"].config
        replace_prefix:
            scenario_prefixes("reconciled")

    use rule * from reconciled exclude s2_identify_nu_zeta, s2_cross_validate_nu_zeta, s4_identify_chordwise, \
        s5_identify_root, s5_cross_validate_root, s5_identify_trim, \
        s3_alpha_f_counterexample, s5_hart1_tail_counterexample, s5_hart1_collective_counterexample, \
        s6_kink_counterexample, \
        s6_constant_spring_counterexample, \
        s7_damper_counterexample as reconciled_*


include: "workflow/rules/scenarios.smk"
include: "workflow/rules/report.smk"
include: "workflow/rules/publish.smk"


localrules:
    all,
    thesis,
    s2_tables,
    s3_tables,
    s4_tables,
    s5_tables,
    se_tables,
    s6_tables,
    s7_tables,
    beyond_tables,
    scorecard,
    scenario_scorecard,


rule all:
    """Everything: every study dataset, table, figure family, the report and the publish bundle."""
    input:
        STUDY_TARGETS,
        SCENARIO_TARGETS,
        REPORT_TARGETS,
        PUBLISH_TARGETS,
    default_target: True


rule thesis:
    """The thesis studies alone at the stated inputs: their datasets, tables, figure families and the claims scorecard."""
    input:
        THESIS_TARGETS,
        REPORT_TARGETS[1],


check_rule_calls(workflow.rules)


onstart:
    remove_partial_files()


onsuccess:
    print_rule_times()
