package spacetow.desktop;

import com.fasterxml.jackson.databind.JsonNode;
import java.util.NavigableSet;
import java.util.TreeMap;
import spacetow.game.GameSession;
import spacetow.input.InputFrame;
import spacetow.trace.DoubleBits;
import spacetow.trace.StateRecord;
import spacetow.trace.Trace;
import spacetow.trace.TraceSessions;

/**
 * A game trace played back by re-simulating its inputs in a fresh session, positioned at any update
 * of the trace. Every recorded state hash and keyframe hash passed on the way is checked, so what
 * is shown is what was recorded, and a mismatch is reported with its update.
 *
 * <p>Seeking forward steps on from the current update. Seeking backward shows a kept frame when
 * the target is among the last {@link #KEPT} updates simulated (so stepping back is instant), and
 * otherwise starts a new session: a game trace's keyframes hold the engine's state but not the
 * session's own (phase, rope, frozen flags, camera), so, as in the replayer, keyframes are the seek
 * stops and check points rather than restore points. Not thread-safe: one thread (the viewer's
 * simulation thread) drives it.
 */
final class TracePlayback {
    /** Frames kept for stepping back without re-simulating: about 5 s of play. */
    static final int KEPT = 256;

    private final Trace trace;
    private final TreeMap<Long, ViewFrame> kept = new TreeMap<>();
    private GameSession session;
    private InputFrame last = InputFrame.NONE;
    /** Updates the session has done. */
    private long simulated;
    /** The update shown: {@link #simulated}, or an earlier one from {@link #kept}. */
    private long position;
    private long divergedAt;

    TracePlayback(Trace trace) {
        this.trace = trace;
        this.session = TraceSessions.gameSession(trace.run());
    }

    /** Updates done: 0 before the first update, {@link #length()} at the end. */
    long position() {
        return position;
    }

    long length() {
        return trace.updates();
    }

    /** The first update whose re-simulated hash differed from the trace's, or 0 when none so far. */
    long divergedAt() {
        return divergedAt;
    }

    /** Update numbers of the trace's keyframes, ascending. */
    NavigableSet<Long> keyframes() {
        return trace.keyframes().navigableKeySet();
    }

    /** Moves to just after update {@code target} (clamped to 0 .. length). */
    void seek(long target) {
        long goal = Math.max(0, Math.min(length(), target));
        if (goal < simulated && !kept.containsKey(goal)) {
            session = TraceSessions.gameSession(trace.run());
            simulated = 0;
            last = InputFrame.NONE;
            kept.clear();
        }
        while (simulated < goal) {
            simulateOne(goal);
        }
        position = goal;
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
        int index = (int) simulated;
        last = index < trace.inputs().size() ? trace.inputs().get(index) : InputFrame.NONE;
        session.step(last);
        simulated++;
        check(simulated);
        if (goal - simulated < KEPT) {
            kept.put(simulated, Frames.of(session, last, ""));
            while (kept.size() > KEPT) {
                kept.pollFirstEntry();
            }
        }
    }

    private void check(long update) {
        if (divergedAt != 0) {
            return;
        }
        StateRecord state = trace.states().get(update);
        if (state != null && state.hash() != session.stateHash()) {
            divergedAt = update;
            return;
        }
        JsonNode keyframe = trace.keyframes().get(update);
        JsonNode world = keyframe == null ? null : keyframe.get("world");
        if (world != null && world.has("stateHash")
                && !world.get("stateHash").asText().equals(DoubleBits.hex64(session.stateHash()))) {
            divergedAt = update;
        }
    }
}
