package spacetow.trace;

import com.fasterxml.jackson.databind.JsonNode;
import crappy.dynamics.BodyType;
import crappy.world.BodySnapshot;
import crappy.world.StateHash;
import crappy.world.WorldSnapshot;
import java.nio.charset.StandardCharsets;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import java.util.function.LongConsumer;
import java.util.function.UnaryOperator;
import spacetow.game.GameEvent;
import spacetow.game.SessionState;
import spacetow.input.InputFrame;
import spacetow.level.LevelDef;
import spacetow.level.SceneDef;

/**
 * Re-simulates a trace from its own level, configuration, seed and inputs and compares every
 * recorded update: the state hash first, and on a mismatch each body field by its bits; then the
 * update's events, and every keyframe against the re-simulation's full state. Stops at the first
 * difference.
 *
 * <p>{@code from}: comparison starts at that update. The simulation resumes at the nearest
 * keyframe at or before it when that keyframe can be restored (always for plain scenes; for games
 * when it holds the session's own state, as every keyframe written now does). Otherwise (a game
 * keyframe of an older recording) the run is re-simulated from the start, and every keyframe on
 * the way is checked against the re-simulation.
 *
 * <p>A branched trace ({@link Trace#parentUpdate()}) starts from its first keyframe: a replay
 * restores it and compares from the update after it.
 *
 * <p>A trace whose hashes were made by another state-hash definition than this engine's
 * ({@link Trace#hashDefinition()}: another {@code hash_version}, or none) is compared by its
 * states' bits alone: every body field of every recorded state and every keyframe value except the
 * hashes. The result's note says so.
 */
public final class Replayer {
    /** Updates between two progress reports. */
    public static final int PROGRESS_EVERY = 250;

    private final TraceUpdates trace;
    private final UnaryOperator<SceneDef> sceneHook;
    private final UnaryOperator<LevelDef> levelHook;
    private final TraceJson.Buffer json = new TraceJson.Buffer();
    /** Whether the trace's hashes are of this engine's definition, so that they can be compared. */
    private final boolean hashes;
    /** Whether the result keeps the hash of every update ({@link ReplayResult#hashes()}). */
    private final boolean keepHashes;
    /** Where the hash of every update goes when an upgrade recomputes them, or null. */
    private final SpilledHashes spilledHashes;
    /** Bits mode: a recorded hash differed from the re-simulated one while every body matched. */
    private boolean hashesDisagreed;

    public Replayer(Trace trace) {
        this(trace, UnaryOperator.identity(), UnaryOperator.identity());
    }

    /**
     * A replayer of a trace walked update by update ({@link TraceStream}): each update is let go
     * of once compared, the rest of the trace is read (not kept) after a divergence so that its
     * length is known and a file damaged further on is still refused, and the result keeps no
     * per-update hashes (its {@link ReplayResult#hashes()} is empty), so memory does not grow
     * with the trace.
     */
    public static Replayer walking(TraceUpdates trace) {
        return new Replayer(trace, UnaryOperator.identity(), UnaryOperator.identity(), false, null);
    }

    /**
     * As {@link #walking}, but the hash of every update is handed to {@code hashes} (a scratch
     * file, not memory): what an upgrade that recomputes a trace's hashes writes back.
     */
    static Replayer walkingWithHashes(TraceUpdates trace, SpilledHashes hashes) {
        return new Replayer(trace, UnaryOperator.identity(), UnaryOperator.identity(), false, hashes);
    }

    /** A replayer whose level or scene is altered before building (tests: a 1-ulp change to a start value). */
    Replayer(Trace trace, UnaryOperator<SceneDef> sceneHook, UnaryOperator<LevelDef> levelHook) {
        this(trace, sceneHook, levelHook, true, null);
    }

    private Replayer(TraceUpdates trace, UnaryOperator<SceneDef> sceneHook, UnaryOperator<LevelDef> levelHook,
            boolean keepHashes, SpilledHashes spilledHashes) {
        this.trace = trace;
        this.keepHashes = keepHashes;
        this.spilledHashes = spilledHashes;
        this.sceneHook = sceneHook;
        this.levelHook = levelHook;
        this.hashes = trace.hashDefinition() == StateHash.DEFINITION;
    }

    /**
     * Whether a replay from {@code from} resumes at a keyframe (the nearest at or before it can be
     * restored), so that it needs no message before that keyframe ({@link TraceReader#readFrom}).
     */
    public boolean canResume(long from) {
        Map.Entry<Long, JsonNode> keyframe = trace.keyframeAtOrBefore(from);
        return keyframe != null && canRestore(keyframe.getValue());
    }

    /** The whole trace: from update 1, or for a branched trace from the update after its first keyframe. */
    public ReplayResult replay() {
        return replay(trace.firstUpdate());
    }

    /** Compares updates {@code from} .. the last; rejects an update outside the trace. */
    public ReplayResult replay(long from) {
        return replay(from, update -> {
        });
    }

    /**
     * As {@link #replay(long)}, telling {@code progress} the update reached every
     * {@link #PROGRESS_EVERY} updates (for a progress display; it cannot affect the replay).
     */
    public ReplayResult replay(long from, LongConsumer progress) {
        if (from < trace.firstUpdate() || !trace.has(from)) {
            throw outside(from);
        }
        return walk(from, trace.keyframeAtOrBefore(from), progress);
    }

    /**
     * As {@link #replay(long, LongConsumer)}, but resuming at {@code keyframe} (the trace's keyframe
     * of an update at or before {@code from}, already read) when it can be restored, or from the
     * start when it is null, without reading ahead to {@code from}: a trace walked
     * ({@link TraceStream}) is then held only a window at a time however far {@code from} is from
     * where the simulation starts. A {@code from} past the end is rejected once the end is reached.
     */
    ReplayResult replay(long from, Map.Entry<Long, JsonNode> keyframe, LongConsumer progress) {
        if (from < trace.firstUpdate()) {
            throw outside(from);
        }
        return walk(from, keyframe, progress);
    }

    /** Whether the simulation can resume at {@code keyframe} (for a game: it holds the session's state). */
    boolean canRestore(JsonNode keyframe) {
        return Simulations.build(trace.run(), sceneHook, levelHook).canRestore(keyframe);
    }

    private IllegalArgumentException outside(long from) {
        return new IllegalArgumentException("--from must be an update from " + trace.firstUpdate() + " to "
                + trace.finish() + " but was " + from);
    }

    /** Resumes at {@code keyframe} when it can be restored, else re-simulates from the start. */
    private ReplayResult walk(long from, Map.Entry<Long, JsonNode> keyframe, LongConsumer progress) {
        Simulation simulation = Simulations.build(trace.run(), sceneHook, levelHook);
        UpdateHashes hashes = new UpdateHashes(keepHashes, spilledHashes);
        long start = 0;
        if (keyframe != null && simulation.canRestore(keyframe.getValue())) {
            simulation.restore(keyframe.getValue(), "/keyframes message of update " + keyframe.getKey());
            start = keyframe.getKey();
            hashes.put(start, simulation.stateHash());
        } else if (trace.parentUpdate() > 0) {
            throw new TraceFormatException("a branched trace starts with a keyframe of update " + trace.parentUpdate()
                    + " that restores the run, but " + (keyframe == null ? "it has none"
                    : "its keyframe of update " + keyframe.getKey() + " has no session object"));
        }
        long compared = 0;
        for (long k = start + 1; trace.has(k); k++) {
            List<GameEvent> events = simulation.step(frame(k));
            hashes.put(k, simulation.stateHash());
            if (k % PROGRESS_EVERY == 0) {
                progress.accept(k);
            }
            Divergence divergence = null;
            if (k >= from) {
                StateRecord recorded = trace.state(k);
                if (recorded != null) {
                    compared++;
                    divergence = compareState(recorded, simulation);
                }
                if (divergence == null) {
                    divergence = compareEvents(k, events);
                }
            }
            if (divergence == null && trace.keyframe(k) != null && (k >= from || start == 0)) {
                divergence = compareKeyframe(k, simulation);
            }
            if (divergence != null) {
                return new ReplayResult(from, k, start, compared, divergence, hashes.all(trace.finish()), hashNote());
            }
            trace.release(k);
        }
        long updates = trace.updates();
        if (updates < from) {
            throw outside(from);
        }
        return new ReplayResult(from, updates, start, compared, null, hashes.all(updates), hashNote());
    }

    /** One line when the hashes were not compared, saying why; null when they were. */
    private String hashNote() {
        int recorded = trace.hashDefinition();
        if (hashes) {
            return null;
        }
        if (recorded > 0) {
            return "recorded with state-hash definition " + recorded + ", this engine hashes with definition "
                    + StateHash.DEFINITION + ": states compared by their bits, hashes not compared";
        }
        return hashesDisagreed
                ? "no hash_version in its metadata and its hashes are of another state-hash definition than this"
                        + " engine's (" + StateHash.DEFINITION + "): states compared by their bits, hashes not compared"
                : null;
    }

    private InputFrame frame(long update) {
        InputFrame frame = trace.input(update);
        return frame == null ? InputFrame.NONE : frame;
    }

    /**
     * Hash first; on a mismatch the bodies present, then each field of each body, by bits. With
     * hashes of another definition, the bodies and their fields only.
     */
    private Divergence compareState(StateRecord recorded, Simulation simulation) {
        long actualHash = simulation.stateHash();
        if (hashes && actualHash == recorded.hash()) {
            return null;
        }
        WorldSnapshot snapshot = simulation.snapshot();
        List<BodySnapshot> moving = new ArrayList<>();
        for (BodySnapshot b : snapshot.bodies()) {
            if (b.type() != BodyType.STATIC) {
                moving.add(b);
            }
        }
        long update = recorded.update();
        for (BodyRow row : recorded.bodies()) {
            BodySnapshot actual = snapshot.body(row.id());
            if (actual == null || actual.type() == BodyType.STATIC) {
                return new Divergence(update, row.label(), "body", "present", "absent");
            }
            for (BodyField field : BodyField.values()) {
                double expected = row.value(field);
                double got = field.of(actual);
                if (Double.doubleToRawLongBits(expected) != Double.doubleToRawLongBits(got)) {
                    return new Divergence(update, row.label(), field.key(), DoubleBits.describe(expected),
                            DoubleBits.describe(got));
                }
            }
        }
        for (BodySnapshot b : moving) {
            if (recorded.body(b.id()) == null) {
                return new Divergence(update, b.id() + " (" + simulation.role(b.id(), b.tags()) + ")", "body", "absent",
                        "present");
            }
        }
        if (!hashes) {
            hashesDisagreed |= actualHash != recorded.hash();
            return null;
        }
        // Same moving bodies and values: the difference is in what else the hash covers (static bodies, count).
        return new Divergence(update, "", "hash", DoubleBits.hex64(recorded.hash()), DoubleBits.hex64(actualHash));
    }

    private Divergence compareEvents(long update, List<GameEvent> events) {
        List<String> expected = trace.events(update);
        List<String> actual = new ArrayList<>(events.size());
        for (GameEvent event : events) {
            actual.add(new String(json.write(g -> EventJson.write(g, update, event)), StandardCharsets.UTF_8));
        }
        for (int i = 0; i < Math.max(expected.size(), actual.size()); i++) {
            String e = i < expected.size() ? expected.get(i) : "no event";
            String a = i < actual.size() ? actual.get(i) : "no event";
            if (!e.equals(a)) {
                return new Divergence(update, "", "event", e, a);
            }
        }
        return null;
    }

    /**
     * The keyframe's world object, and its session object when it has one, against the
     * re-simulation's, compared as their exact (bits-only) JSON, leaving out the anchors of contact
     * points that are not anchored ({@link KeyframeComparison}).
     */
    private Divergence compareKeyframe(long update, Simulation simulation) {
        JsonNode keyframe = trace.keyframe(update);
        Divergence world = compareKeyframePart(update, "world", TraceJson.child(keyframe, "world", "/keyframes message"),
                json.write(g -> KeyframeCodec.write(g, simulation.captureWorld())));
        JsonNode session = keyframe.get("session");
        if (world != null || session == null || session.isNull()) {
            return world;
        }
        Optional<SessionState> actual = simulation.captureSession();
        if (actual.isEmpty()) {
            return new Divergence(update, "", "keyframe session", "present", "absent");
        }
        return compareKeyframePart(update, "session", session, json.write(g -> SessionCodec.write(g, actual.get())));
    }

    private Divergence compareKeyframePart(long update, String name, JsonNode recorded, byte[] actualJson) {
        JsonNode actual = TraceJson.parse(actualJson, "re-simulated keyframe");
        String path = KeyframeComparison.firstDifference(name, recorded, actual, hashes);
        if (path == null) {
            return null;
        }
        return new Divergence(update, "", "keyframe " + path, JsonPaths.leaf(recorded, path), JsonPaths.leaf(actual, path));
    }
}
