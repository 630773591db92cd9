"""The README's cluster command (`snakemake --profile workflow/profiles/slurm`) through
Snakemake's own SLURM executor, with stand-ins for sbatch, srun, scontrol, sacct and
scancel that run each job at once on this machine: the workflow loads without --cores,
the profile's resources reach sbatch, a job's state is read back, and a failing job is
reported with its log. No Slurm needed; the real single-node check, with a real
scheduler, is `bash tools/slurm-check.sh` (docs/cluster.md)."""
import os
import shutil
import stat
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
README_CMD = ["snakemake", "--profile", "workflow/profiles/slurm"]

FAKES = {
    # Submits by starting the --wrap command in the background (detached from sbatch's
    # stdout, which Snakemake reads to the end), as job N with SLURM_JOB_ID=N.
    "sbatch": r"""#!/bin/bash
set -e
state=$FAKE_SLURM_STATE
id=$(( $(cat "$state/next" 2>/dev/null || echo 0) + 1 )); echo $id > "$state/next"
printf '%s\n' "$@" > "$state/$id.args"
out=slurm-%j.out dir=. wrap=
while [ $# -gt 0 ]; do
  case $1 in
    -o) out=$2; shift 2 ;;
    -D) dir=$2; shift 2 ;;
    --wrap=*) wrap=${1#--wrap=}; shift ;;
    *) shift ;;
  esac
done
out=${out//%j/$id}
( cd "$dir"; rc=0; SLURM_JOB_ID=$id bash -c "$wrap" > "$out" 2>&1 || rc=$?; echo $rc > "$state/$id.rc" ) \
  < /dev/null > /dev/null 2>&1 &
echo "Submitted batch job $id"
""",
    "srun": r"""#!/bin/bash
while [ "${1#-}" != "$1" ]; do shift; done
exec "$@"
""",
    "scontrol": r"""#!/bin/bash
id=${!#}
rc_file=$FAKE_SLURM_STATE/$id.rc
if [ ! -e "$rc_file" ]; then s=RUNNING; elif [ "$(cat "$rc_file")" = 0 ]; then s=COMPLETED; else s=FAILED; fi
echo "JobId=$id JobName=fake JobState=$s Reason=None"
""",
    # A cluster without accounting, like tools/slurm-local.sh's.
    "sacct": "#!/bin/bash\necho 'sacct: error: Slurm accounting storage is disabled' >&2\nexit 1\n",
    "scancel": "#!/bin/bash\nexit 0\n",
}


@pytest.fixture
def fake_slurm(tmp_path):
    bin_dir, state = tmp_path / "bin", tmp_path / "state"
    bin_dir.mkdir()
    state.mkdir()
    for name, text in FAKES.items():
        p = bin_dir / name
        p.write_text(text)
        p.chmod(p.stat().st_mode | stat.S_IXUSR)
    env = dict(os.environ, PATH=f"{bin_dir}:{os.environ['PATH']}", FAKE_SLURM_STATE=str(state),
               USER=os.environ.get("USER") or "root")
    return env, state


def run_profile(env, preset, target, *configfiles):
    # Targets before the options: Snakemake 7 appends a profile's options to the command line.
    cmd = README_CMD + [target, "--configfile", "config/smoke.yaml", *configfiles, "--config", f"preset={preset}"]
    return subprocess.run(cmd, cwd=ROOT, env=env, capture_output=True, text=True, timeout=600)


def test_readme_cluster_command_runs_a_job_through_the_slurm_executor(fake_slurm):
    env, state = fake_slurm
    preset = "slurm-profile-test"
    shutil.rmtree(ROOT / "results" / preset, ignore_errors=True)
    r = run_profile(env, preset, f"results/{preset}/r1/packing/loose_1MPa.h5")
    assert r.returncode == 0, r.stdout[-3000:] + r.stderr[-3000:]
    assert (ROOT / "results" / preset / "r1/packing/loose_1MPa.h5").stat().st_size > 1000
    args = (state / "1.args").read_text().split("\n")
    # The profile's partition, run time and memory, and the rule's threads, as sbatch options.
    for opt in (["-p", "compute"], ["-t", "240"], ["--mem", "4000"]):
        i = args.index(opt[0])
        assert args[i + 1] == opt[1], args
    assert "--cpus-per-task=1" in args, args
    shutil.rmtree(ROOT / "results" / preset, ignore_errors=True)


def test_a_failing_cluster_job_names_its_log(fake_slurm, tmp_path):
    env, state = fake_slurm
    preset = "slurm-profile-fail"
    shutil.rmtree(ROOT / "results" / preset, ignore_errors=True)
    # Too dense a start for 200 grains: the packing job fails at once (--config would pass
    # the number as a string).
    impossible = tmp_path / "impossible.yaml"
    impossible.write_text("packing: {initial_porosity: 0.3}\n")
    r = run_profile(env, preset, f"results/{preset}/r1/packing/loose_1MPa.h5", str(impossible))
    out = r.stdout + r.stderr
    assert r.returncode != 0, out[-3000:]
    rule_log = f"results/{preset}/logs/r1/packing/loose_1MPa.log"
    assert "SLURM-job '1' failed, SLURM status is: 'FAILED'" in out, out[-3000:]
    # The rule's log and the Slurm job's log, on one line.
    assert f"log: {rule_log}, .snakemake/slurm_logs/rule_pack/1.log (check log file(s)" in out, out[-3000:]
    assert "could place only" in (ROOT / rule_log).read_text()
    shutil.rmtree(ROOT / "results" / preset, ignore_errors=True)
