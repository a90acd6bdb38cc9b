package spacetow.trace;

import com.fasterxml.jackson.databind.JsonNode;
import crappy.world.BodySnapshot;
import crappy.world.StateHash;
import crappy.world.WorldSnapshot;
import java.io.IOException;
import java.nio.file.Path;
import java.util.List;
import java.util.Map;
import spacetow.input.InputFrame;

/**
 * A run continued from update {@code at} of a recorded game trace with other inputs ({@code record
 * --from-trace T --at N}): the parent's level, configuration and seed, its simulation brought to
 * the end of update {@code at}. It resumes at the parent's nearest keyframe at or before
 * {@code at} that restores the run, and re-simulates from the start when there is none (a format-1
 * trace whose keyframes have no session object); either way it checks the parent's recorded states
 * on the way, so a branch never starts from a state the parent did not have.
 */
public final class Branch {
    private final RunInfo run;
    private final long at;
    private final Simulation simulation;

    private Branch(RunInfo run, long at, Simulation simulation) {
        this.run = run;
        this.at = at;
        this.simulation = simulation;
    }

    /**
     * The branch of {@code parent} (read from {@code parentFile}, which the metadata names by its
     * file name and the SHA-256 of its bytes) after update {@code at}, to be driven by the input
     * script {@code inputName} of text {@code scriptText}. An update outside the parent, a parent
     * that is not a game or does not replay up to {@code at} is an {@link IllegalArgumentException}
     * saying so.
     */
    public static Branch of(Trace parent, Path parentFile, long at, String inputName, String scriptText)
            throws IOException {
        if (!parent.run().kind().equals("game")) {
            throw new IllegalArgumentException("is a " + parent.run().kind() + " trace, expected a game trace (a"
                    + " branch continues a game with other inputs)");
        }
        long first = Math.max(1, parent.parentUpdate());
        if (at < first || at > parent.updates()) {
            throw new IllegalArgumentException("--at must be an update from " + first + " to " + parent.updates()
                    + " (the trace's length) but was " + at);
        }
        Simulation simulation = Simulations.build(parent.run());
        long start = restore(parent, at, simulation);
        // Hashes of another definition cannot be checked; the states then are, by their bits.
        boolean hashes = parent.hashDefinition() == StateHash.DEFINITION;
        for (long k = start + 1; k <= at; k++) {
            simulation.step(frame(parent.inputs(), k));
            StateRecord recorded = parent.states().get(k);
            if (recorded != null && !hashes) {
                checkBits(recorded, simulation, at);
            } else if (recorded != null && recorded.hash() != simulation.stateHash()) {
                throw new IllegalArgumentException("does not replay up to update " + at + ": its state hash at update "
                        + k + " is " + DoubleBits.hex64(recorded.hash()) + " but the re-simulation gives "
                        + DoubleBits.hex64(simulation.stateHash()) + " ('spacetow replay' shows where)");
            }
        }
        Parent named = new Parent(parentFile.getFileName().toString(), Sha256.hex(parentFile), at,
                simulation.stateHash());
        RunInfo run = parent.run().branchedFrom(named, inputName, Sha256.hex(scriptText));
        return new Branch(run, at, simulation);
    }

    private static void checkBits(StateRecord recorded, Simulation simulation, long at) {
        WorldSnapshot snapshot = simulation.snapshot();
        for (BodyRow row : recorded.bodies()) {
            BodySnapshot actual = snapshot.body(row.id());
            for (BodyField field : BodyField.values()) {
                if (actual == null || Double.doubleToRawLongBits(row.value(field)) != Double.doubleToRawLongBits(field.of(actual))) {
                    throw new IllegalArgumentException("does not replay up to update " + at + ": at update "
                            + recorded.update() + " body " + row.label() + " differs in " + field.key()
                            + " ('spacetow replay' shows where)");
                }
            }
        }
    }

    /** Restores the nearest restorable keyframe at or before {@code at}; returns its update, 0 when there is none. */
    private static long restore(Trace parent, long at, Simulation simulation) {
        Map.Entry<Long, JsonNode> keyframe = parent.keyframes().floorEntry(at);
        while (keyframe != null && !simulation.canRestore(keyframe.getValue())) {
            keyframe = parent.keyframes().lowerEntry(keyframe.getKey());
        }
        if (keyframe == null) {
            if (parent.parentUpdate() > 0) {
                throw new IllegalArgumentException("is a branched trace without a keyframe that restores the run at"
                        + " update " + parent.parentUpdate() + ", where it starts");
            }
            return 0;
        }
        simulation.restore(keyframe.getValue(), "/keyframes message of update " + keyframe.getKey());
        return keyframe.getKey();
    }

    private static InputFrame frame(List<InputFrame> inputs, long update) {
        return update - 1 < inputs.size() ? inputs.get((int) (update - 1)) : InputFrame.NONE;
    }

    /** The branch's run: the parent's, with the new input script and the parent named. */
    public RunInfo run() {
        return run;
    }

    /** The parent's update the branch continues from: its first keyframe. */
    public long at() {
        return at;
    }

    Simulation simulation() {
        return simulation;
    }
}
