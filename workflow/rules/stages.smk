# The rules, made from the registry twostep.stages (STAGES, PLOTS): one rule per once-per-run stage
# or figure job, one per batch of jobs.cases_per_batch cases for the per-case ones (slamming_batch1,
# ...), one per method variant running the stages it recomputes (variant_wagner), and for
# each per-case stage a target rule of its name that builds it for every case
# (`snakemake -j2 slamming`).


for _rule, _name, _ids, _case_logs in ONCE + BATCHED:

    rule:
        name:
            _rule
        input:
            job_inputs(_name, _ids),
        output:
            job_outputs(_name, _ids),
        log:
            **job_logs(_rule, _name, _ids, _case_logs),
        benchmark:
            f"logs/benchmark/{_rule}.tsv"
        priority: priority(_name)
        threads: 1
        resources:
            **job_resources(_name, _ids),
        params:
            module=module_of(_name),
            # a function: the ensemble's params hold "{case}" templates, which Snakemake would
            # take for wildcards in a string
            config=lambda wildcards, _p=params_json(config, _name): _p,
            cases=cases_json(_ids),
            args=f"--log-dir logs/{_name}" if _case_logs else "",
        shell:
            STAGE_COMMAND


for _rule, _variant in VARIANT_JOBS:

    rule:
        name:
            _rule
        input:
            variant_inputs(_variant),
        output:
            variant_outputs_of(_variant),
        log:
            **variant_logs(_rule, _variant),
        benchmark:
            f"{log_dir(_variant)}/benchmark/{_rule}.tsv"
        priority: variant_priority(_variant)
        threads: 1
        resources:
            **variant_resources(_variant),
        params:
            module="twostep.stages",
            config=lambda wildcards, _p=variant_params(_variant): _p,
            cases=cases_json(CASES),
            args=variant_args(_variant),
        shell:
            STAGE_COMMAND


for _name in [n for n, s in STAGES.items() if s.per_case and n not in SKIPPED]:

    rule:
        name:
            _name
        input:
            stage_tables(_name, config, job_ids(config, _name), "outputs"),
