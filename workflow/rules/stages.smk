# The rules, made from the registry twostep.stages (STAGES, PLOTS): one rule per once-per-run stage
# or figure job, one per batch of jobs.cases_per_batch cases for the per-case ones (slamming_batch1,
# ...), and for each per-case stage a target rule of its name that builds it for every case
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
        params:
            module=module_of(_name),
            config=params_json(config, _name),
            cases=cases_json(_ids),
            log_args=f"--log-dir logs/{_name}" if _case_logs else "",
        shell:
            STAGE_COMMAND


for _name in [n for n, s in STAGES.items() if s.per_case]:

    rule:
        name:
            _name
        input:
            stage_tables(_name, config, CASES, "outputs"),
