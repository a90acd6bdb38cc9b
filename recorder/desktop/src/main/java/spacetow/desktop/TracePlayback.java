package spacetow.desktop;

import com.fasterxml.jackson.databind.JsonNode;
import java.util.Map;
import java.util.Optional;
import java.util.TreeMap;
import spacetow.game.GameSession;
import spacetow.input.InputFrame;
import spacetow.trace.DoubleBits;
import spacetow.trace.Trace;
import spacetow.trace.TraceSessions;

/**
 * A game trace played back by re-simulating its inputs in a fresh session, positioned at any update
 * of the trace. Every recorded state hash and keyframe hash passed on the way is checked, so what
 * is shown is what was recorded, and a mismatch is reported with its update.
 *
 * <p>Seeking shows a kept frame when the target is among the last {@link #KEPT} updates simulated
 * (so stepping back is instant). Otherwise it resumes the session at the nearest keyframe at or
 * before the target when that is ahead of the current update or the target lies behind it (as
 * {@code replay --from} does), and steps on from there. A trace whose keyframes carry no game state
 * (written before they had it) is re-simulated from its start instead. The trace is read a
 * window (from a keyframe to the next, or fewer updates) at a time through its indexes
 * ({@link TraceWindows}), so a seek reads only the windows from its keyframe to its target and
 * memory holds one window. Not thread-safe: one thread (the viewer's simulation thread) drives it.
 */
final class TracePlayback {
    /** Frames kept for stepping back without re-simulating: about 5 s of play. */
    static final int KEPT = 256;

    private final TraceWindows trace;
    private final TreeMap<Long, ViewFrame> kept = new TreeMap<>();
    private GameSession session;
    private InputFrame last = InputFrame.NONE;
    /** Updates the session has done. */
    private long simulated;
    /** The update shown: {@link #simulated}, or an earlier one from {@link #kept}. */
    private long position;
    private long divergedAt;
    /** Updates stepped in all, for seeing what a seek cost. */
    private long work;

    /** Plays a trace already read whole. */
    TracePlayback(Trace trace) {
        this(TraceWindows.whole(trace));
    }

    TracePlayback(TraceWindows trace) {
        this.trace = trace;
        this.session = TraceSessions.gameSession(trace.run());
        if (trace.start() > 0) {
            restartFromStart();
            position = simulated;
        }
    }

    /** Updates done: 0 before the first update, {@link #length()} at the end. */
    long position() {
        return position;
    }

    long length() {
        return trace.length();
    }

    /** The first update whose re-simulated hash differed from the trace's, or 0 when none so far. */
    long divergedAt() {
        return divergedAt;
    }

    /** Updates stepped since this playback was made (seeks through kept frames or keyframes cost fewer). */
    long updatesStepped() {
        return work;
    }

    /** Update numbers of the trace's keyframes. */
    Keyframes keyframes() {
        return trace.keyframes();
    }

    /** Moves to just after update {@code target} (clamped to 0 .. length, or a branch's first keyframe .. length). */
    void seek(long target) {
        long goal = Math.max(trace.start(), Math.min(length(), target));
        if (!kept.containsKey(goal) && !resumeAtKeyframeBefore(goal) && goal < simulated) {
            restartFromStart();
        }
        while (simulated < goal) {
            simulateOne(goal);
        }
        position = goal;
    }

    /**
     * Resumes at the nearest keyframe at or before {@code goal} when it saves simulating: it lies
     * ahead of the current update, or {@code goal} lies behind it. False when no keyframe serves.
     */
    private boolean resumeAtKeyframeBefore(long goal) {
        Long at = trace.keyframes().floor(goal);
        if (at == null || (at <= simulated && goal >= simulated)) {
            return false;
        }
        Map.Entry<Long, JsonNode> keyframe = trace.keyframeAtOrBefore(goal);
        if (keyframe == null) {
            return false;
        }
        long update = keyframe.getKey();
        Optional<GameSession> resumed = TraceSessions.resumedAt(trace.run(), keyframe.getValue(), update);
        resumed.ifPresent(s -> restart(s, update));
        return resumed.isPresent();
    }

    /**
     * Back to where the trace starts: a fresh session, or for a branch its first keyframe (the
     * updates before it are its parent's, not in the trace).
     */
    private void restartFromStart() {
        Map.Entry<Long, JsonNode> first = trace.start() == 0 ? null : trace.keyframeAtOrBefore(trace.start());
        Optional<GameSession> resumed = first == null ? Optional.empty()
                : TraceSessions.resumedAt(trace.run(), first.getValue(), first.getKey());
        if (trace.start() > 0 && resumed.isEmpty()) {
            throw new IllegalStateException("a branched trace without a keyframe that restores update " + trace.start());
        }
        restart(resumed.orElseGet(() -> TraceSessions.gameSession(trace.run())), trace.start());
    }

    /** Continues from {@code fresh}, which has done {@code updates} updates. */
    private void restart(GameSession fresh, long updates) {
        session = fresh;
        simulated = updates;
        last = updates >= 1 ? input(updates) : InputFrame.NONE;
        kept.clear();
    }

    /** One update forward, unless at the end. */
    void step() {
        seek(position + 1);
    }

    /** The frame to show now. */
    ViewFrame frame(String status) {
        ViewFrame frame = position == simulated ? null : kept.get(position);
        return frame == null ? Frames.of(session, last, status) : frame.withStatus(status);
    }

    /** Steps the session once; keeps the frame when it is among the last {@link #KEPT} before {@code goal}. */
    private void simulateOne(long goal) {
        last = input(simulated + 1);
        session.step(last);
        simulated++;
        work++;
        check(simulated);
        if (goal - simulated < KEPT) {
            kept.put(simulated, Frames.of(session, last, ""));
            while (kept.size() > KEPT) {
                kept.pollFirstEntry();
            }
        }
    }

    /** The input that drove {@code update}, or none past the recorded inputs. */
    private InputFrame input(long update) {
        if (update <= trace.start()) {
            return InputFrame.NONE; // the parent's input, not in a branched trace
        }
        InputFrame input = trace.holding(update).input(update);
        return input == null ? InputFrame.NONE : input;
    }

    private void check(long update) {
        if (divergedAt != 0) {
            return;
        }
        UpdateWindow window = trace.holding(update);
        if (window.hasState(update) && window.stateHash(update) != session.stateHash()) {
            divergedAt = update;
            return;
        }
        JsonNode keyframe = window.keyframe(update);
        JsonNode world = keyframe == null ? null : keyframe.get("world");
        if (world != null && world.has("stateHash")
                && !world.get("stateHash").asText().equals(DoubleBits.hex64(session.stateHash()))) {
            divergedAt = update;
        }
    }
}
