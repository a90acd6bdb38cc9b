package crappy.determinism;

import static org.junit.jupiter.api.Assertions.assertEquals;

import crappy.dynamics.Integrator;
import crappy.world.StateHash;
import crappy.world.World;
import crappy.world.WorldConfig;
import crappy.world.WorldState;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.EnumSource;

/** Capture at update 400 of a 1000-update connector scene, run on, restore, continue: identical hashes. */
class SnapshotRestoreTest {
    private static final int TOTAL = 1000;
    private static final int CAPTURE_AT = 400;

    @ParameterizedTest
    @EnumSource(value = Integrator.class, names = {"SEMI_IMPLICIT_EULER", "RK4"})
    void restoringTheUpdate400StateContinuesBitForBit(Integrator integrator) {
        WorldConfig config = integrator == Integrator.SEMI_IMPLICIT_EULER ? WorldConfig.DEFAULT
                : DeterminismScene.light(integrator);
        long[] reference = DeterminismScene.hashes(config, TOTAL);

        World world = DeterminismScene.build(config);
        world.update();
        DeterminismScene.continueTo(world, CAPTURE_AT);
        WorldState state = world.capture();
        assertEquals(reference[CAPTURE_AT - 1], state.stateHash());
        // Run on past the capture, so the restore has real work to undo (a removal at 300 is before,
        // the addition at 350 before too; everything after 400 moves every body).
        DeterminismScene.continueTo(world, 700);
        world.restore(state);
        assertEquals(CAPTURE_AT, world.updateCount());
        assertEquals(reference[CAPTURE_AT - 1], world.stateHash());
        long[] resumed = DeterminismScene.continueTo(world, TOTAL);
        for (int i = 0; i < resumed.length; i++) {
            int update = CAPTURE_AT + 1 + i;
            assertEquals(StateHash.hex(reference[update - 1]), StateHash.hex(resumed[i]), "hash at update " + update);
        }
    }

    @ParameterizedTest
    @EnumSource(value = Integrator.class, names = {"IMPROVED_EULER"})
    void restoringAnEarlierStateBeforeTheScriptedChangesReplaysThem(Integrator integrator) {
        WorldConfig config = DeterminismScene.light(integrator);
        long[] reference = DeterminismScene.hashes(config, 400);
        World world = DeterminismScene.build(config);
        world.update();
        DeterminismScene.continueTo(world, 100);
        WorldState early = world.capture();
        DeterminismScene.continueTo(world, 400);
        world.restore(early);
        long[] resumed = DeterminismScene.continueTo(world, 400);
        for (int i = 0; i < resumed.length; i++) {
            assertEquals(reference[100 + i], resumed[i], "hash at update " + (101 + i));
        }
    }
}
