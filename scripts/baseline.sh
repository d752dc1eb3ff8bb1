#!/bin/bash
# Trains one model of docs/results.md ("Trained models") on s2sim's navtrain and evaluates it on
# navtest, from nothing but a build:
#   bash scripts/baseline.sh MODEL [STAGE]
# MODEL: a training config of python/s2sim/train/configs without .json (ego_mlp,
# transfuser_mini, s2vla_tiny, s2vla_tiny_text, s2vla_tiny_semantic, s2vla_tiny_spatial).
# STAGE: all (default), data, train or eval. Every stage resumes: after an interruption, run
# the same command again. Never run in CI (training takes minutes to hours on 2 cores).
# Environment: DATA (scene stores and samples, default data), RESULTS (default results),
# JOBS (default 2), S2SIM (default build/bin/s2sim), EVAL_SHARD (e.g. 0/4: a part of navtest),
# STEPS (the config's steps unless set) and EVERY (train on every EVERY-th navtrain scene instead
# of the model's default below), for a smaller training budget.
set -euo pipefail
cd "$(dirname "$0")/.."
model=${1:?usage: scripts/baseline.sh MODEL [all|data|train|eval]}
stage=${2:-all}
config=python/s2sim/train/configs/$model.json
[ -f "$config" ] || { echo "scripts/baseline.sh: no training config $config" >&2; exit 2; }
DATA=${DATA:-data}
RESULTS=${RESULTS:-results}
JOBS=${JOBS:-2}
S2SIM=${S2SIM:-build/bin/s2sim}
PY=/usr/bin/python3
export PYTHONPATH=$PWD/python${PYTHONPATH:+:$PYTHONPATH}

# What a model trains on: every K-th navtrain scene, K chosen so that one pass over the samples
# is about the config's steps x batch (4,000 x 8 for TransFuser-mini, 4,000 x 4 for S2-VLA-tiny);
# the renders cost 54 / 104 ms of CPU per sample (docs/models.md).
case $model in
  ego_mlp) features=ego_mlp every=1 agent=s2sim.models.ego_status_mlp:EgoStatusMLPAgent ;;
  transfuser_mini) features=transfuser every=3 agent=s2sim.models.transfuser.agent:TransfuserAgent ;;
  s2vla_tiny*) features=s2vla_tiny every=6 agent=s2sim.models.s2vla.agent:S2VLAAgent ;;
  *) echo "scripts/baseline.sh: no recipe for '$model'" >&2; exit 2 ;;
esac
every=${EVERY:-$every}
train_samples=$DATA/samples/navtrain_${features}_every$every
val_samples=$DATA/samples/navval_$features
run=$RESULTS/train/$model
step() { echo "== $(date -u +%H:%M:%S) $*"; }
# --resume for a run folder an earlier evaluation started.
resume_of() { [ -f "$1/manifest.json" ] && echo --resume || true; }

if [ "$stage" = all ] || [ "$stage" = data ]; then
  for split in navtrain navval navtest; do
    if [ ! -f "$DATA/$split.sqlite" ]; then
      step "generate $split"
      "$S2SIM" scenes generate --split "$split" --out "$DATA" -j "$JOBS"
    fi
  done
  step "export $train_samples"
  "$S2SIM" dataset export --split "$DATA/navtrain.sqlite" --config "$config" --every "$every" \
    --out "$train_samples" --jobs "$JOBS" -q
  step "export $val_samples"
  "$S2SIM" dataset export --split "$DATA/navval.sqlite" --config "$config" \
    --out "$val_samples" --jobs "$JOBS" -q
fi

if [ "$stage" = all ] || [ "$stage" = train ]; then
  step "train $run"
  "$PY" -m s2sim.train "$config" --data "$train_samples" --val "$val_samples" --out "$run" \
    ${STEPS:+--steps "$STEPS"}
fi

if [ "$stage" = all ] || [ "$stage" = eval ]; then
  checkpoint=$run/checkpoints/$(cat "$run/checkpoints/last")
  shard=()
  suffix=
  if [ -n "${EVAL_SHARD:-}" ]; then
    shard=(--shard "$EVAL_SHARD")
    suffix=-shard${EVAL_SHARD/\//of}
  fi
  out=$RESULTS/navtest/$model$suffix
  step "evaluate $checkpoint on navtest (remote) into $out"
  "$S2SIM" eval --split "$DATA/navtest.sqlite" --policy remote "${shard[@]}" $(resume_of "$out") \
    --policy-config "checkpoint=$checkpoint" --jobs "$JOBS" --progress lines --out "$out" \
    --policy-server "$PY -m s2sim.serve $agent --once"
  step "rescore $out with navsim-v2"
  "$S2SIM" rescore "$out" --scorer navsim-v2 --jobs "$JOBS" --progress none
  if [ "$model" = ego_mlp ] || [ "$model" = transfuser_mini ]; then
    module=$run/torchscript.pt
    step "TorchScript $module"
    "$PY" -m s2sim.export_torchscript --checkpoint "$checkpoint" --out "$module"
    OPENBLAS_NUM_THREADS=1 "$S2SIM" eval --split "$DATA/navtest.sqlite" "${shard[@]}" \
      $(resume_of "$out-torchscript") --policy build/plugins/torchscript_policy.so \
      --policy-config "module=$module" --jobs "$JOBS" --progress lines --out "$out-torchscript"
  fi
fi
