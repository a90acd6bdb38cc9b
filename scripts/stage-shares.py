#!/usr/bin/env python3
"""The share of each update stage in a Java Flight Recording of the simulating thread.

    JAVA_OPTS='-XX:StartFlightRecording=filename=rain.jfr,settings=profile' \
        ./spacetow bench scene rain --setting sie/1/1/2/0/this
    scripts/stage-shares.py rain.jfr [THREAD] [LEAVES]

Each execution sample of THREAD (default main) is put in the stage of the innermost frame of its
stack that belongs to one (inlined frames count, as JFR records them), so a helper shared by
stages (Body accessors, Math) counts where it was called from. Samples in no stage (start-up,
class loading, the command's own code) are "other". Prints one line per stage, largest first, the
contact solver's parts (its passes and the once-per-iteration work around them), then the LEAVES (default 20) commonest innermost methods. Needs the JDK's jfr tool on PATH. Not part of
the build or the tests.
"""
import collections
import json
import subprocess
import sys

# stage -> classes (or Class.method) whose frames belong to it; docs/step-pipeline.md names the stages
STAGES = [
    ('solveContacts', ['crappy.dynamics.ContactSolver', 'crappy.dynamics.VelocityPasses',
                       'crappy.dynamics.PositionPasses', 'crappy.dynamics.ContactPreparation',
                       'crappy.dynamics.ImpactPasses', 'crappy.dynamics.WarmStartCache',
                       'crappy.dynamics.SolverBodies', 'crappy.dynamics.SoftStepPasses',
                       'crappy.dynamics.SoftConstraints', 'crappy.dynamics.SoftSchedule',
                       'crappy.dynamics.SoftPreparation', 'crappy.dynamics.SoftFinish',
                       'crappy.dynamics.PairedSoftPasses', 'crappy.dynamics.ContactSprings']),
    ('findPairs', ['crappy.dynamics.PairFinder', 'crappy.collision.BroadPhase', 'crappy.collision.EnlargedPairs',
                   'crappy.collision.StaticIndex', 'crappy.collision.IndexSort', 'crappy.collision.PairBuffer',
                   'crappy.collision.AabbSet', 'crappy.collision.ShapeBounds']),
    ('collide', ['crappy.collision.NarrowPhase', 'crappy.collision.CircleContacts',
                 'crappy.collision.PolygonContacts', 'crappy.dynamics.ContactSet', 'crappy.dynamics.ContactFilter',
                 'crappy.dynamics.Contacts.collide', 'crappy.dynamics.Contacts.collideOnce',
                 'crappy.dynamics.Contacts.collidePair']),
    ('integrate', ['crappy.dynamics.Integrator', 'crappy.dynamics.RungeKuttaScratch',
                   'crappy.dynamics.Dynamics.integrate', 'crappy.dynamics.Dynamics.evaluateForces',
                   'crappy.dynamics.Dynamics.latchUserForces', 'crappy.dynamics.Dynamics.clearUserForces']),
    ('solveJoints', ['crappy.dynamics.Joints']),
    ('dispatchCallbacks', ['crappy.dynamics.CallbackDispatch', 'crappy.dynamics.Contacts.dispatchCallbacks']),
    ('checkFinite', ['crappy.world.FiniteCheck']),
    ('sleep', ['crappy.dynamics.SleepStage', 'crappy.dynamics.Contacts.updateSleep']),
    ('stateHash', ['crappy.world.StateHasher', 'crappy.world.StateHash', 'crappy.world.UpdatedBodies']),
    ('publishSnapshot', ['crappy.world.SnapshotPublisher']),
    ('update (other)', ['crappy.world.World']),
    ('bench (probe, loop)', ['spacetow.bench']),
]


# the solver's parts, for the samples of solveContacts: its passes, and the once-per-iteration work around them
SOLVER_PARTS = [
    ('passes (warm starts, velocity, relax, restitution)',
     ['crappy.dynamics.SoftStepPasses', 'crappy.dynamics.PairedSoftPasses', 'crappy.dynamics.ContactSprings',
      'crappy.dynamics.VelocityPasses', 'crappy.dynamics.PositionPasses', 'crappy.dynamics.ImpactPasses']),
    ('prepare (masses, arms, approach, warm-start match, anchors)',
     ['crappy.dynamics.ContactPreparation', 'crappy.dynamics.SoftPreparation', 'crappy.dynamics.ContactSolver.prepare',
      'crappy.dynamics.ContactSolver.prepareSoft', 'crappy.dynamics.ContactSolver.begin',
      'crappy.dynamics.ContactSolver.takeSlots', 'crappy.dynamics.ContactSolver.solvable']),
    ('schedule and layout', ['crappy.dynamics.SoftSchedule', 'crappy.dynamics.SoftConstraints']),
    ('finish (write-back, flags, warm-start store)',
     ['crappy.dynamics.SoftFinish', 'crappy.dynamics.WarmStartCache', 'crappy.dynamics.ContactSolver.finish',
      'crappy.dynamics.ContactSolver.finishAll', 'crappy.dynamics.ContactSolver.slides']),
    ('solver slots (taken, loaded, stored, displacements)', ['crappy.dynamics.SolverBodies']),
]


def part_of(frames, parts):
    for frame in frames:
        name = frame_name(frame)
        for part, owners in parts:
            if any(name == o or name.startswith(o + '.') or name.startswith(o + '$') for o in owners):
                return part
    return 'rest of solveContacts (solveSoft, solve)'


def frame_name(frame):
    return frame['method']['type']['name'].replace('/', '.') + '.' + frame['method']['name']


def stage_of(frames):
    for frame in frames:
        name = frame_name(frame)
        for stage, owners in STAGES:
            if any(name == o or name.startswith(o + '.') or name.startswith(o + '$') for o in owners):
                return stage
    return 'other'


def main():
    if len(sys.argv) < 2:
        sys.exit('usage: stage-shares.py FILE.jfr [THREAD] [LEAVES]')
    path = sys.argv[1]
    thread = sys.argv[2] if len(sys.argv) > 2 else 'main'
    leaves = int(sys.argv[3]) if len(sys.argv) > 3 else 20
    printed = subprocess.run(['jfr', 'print', '--json', '--stack-depth', '64', '--events', 'jdk.ExecutionSample',
                              path], capture_output=True, text=True, check=True).stdout
    stages = collections.Counter()
    parts = collections.Counter()
    innermost = collections.Counter()
    for event in json.loads(printed)['recording']['events']:
        values = event['values']
        if values['sampledThread']['javaName'] != thread:
            continue
        frames = values['stackTrace']['frames']
        stage = stage_of(frames)
        stages[stage] += 1
        if stage == 'solveContacts':
            parts[part_of(frames, SOLVER_PARTS)] += 1
        innermost[frame_name(frames[0]).rsplit('.', 2)[-2] + '.' + frames[0]['method']['name']] += 1
    total = sum(stages.values())
    if total == 0:
        sys.exit(f'{path}: no execution samples of thread {thread}')
    print(f'{total} samples of thread {thread}')
    for stage, n in stages.most_common():
        print(f'{100.0 * n / total:5.1f}%  {stage}')
    print('inside solveContacts (shares of all samples):')
    for part, n in parts.most_common():
        print(f'{100.0 * n / total:5.1f}%    {part}')
    print('innermost methods:')
    for method, n in innermost.most_common(leaves):
        print(f'{100.0 * n / total:5.1f}%  {method}')


if __name__ == '__main__':
    main()
