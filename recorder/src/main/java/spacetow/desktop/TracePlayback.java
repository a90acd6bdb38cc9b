package spacetow.desktop;

import com.fasterxml.jackson.databind.JsonNode;
import java.util.NavigableSet;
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
 * <p>Seeking forward steps on from the current update. Seeking backward starts a new session:
 * a game trace's keyframes hold the engine's state but not the session's own (phase, rope, frozen
 * flags, camera), so, as in the replayer, keyframes are the seek stops and check points rather than
 * restore points. Not thread-safe: one thread (the viewer's simulation thread) drives it.
 */
final class TracePlayback {
    private final Trace trace;
    private GameSession session;
    private InputFrame last = InputFrame.NONE;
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
        if (goal < position) {
            session = TraceSessions.gameSession(trace.run());
            position = 0;
            last = InputFrame.NONE;
        }
        while (position < goal) {
            step();
        }
    }

    /** One update forward, unless at the end. */
    void step() {
        if (position >= length()) {
            return;
        }
        int index = (int) position;
        last = index < trace.inputs().size() ? trace.inputs().get(index) : InputFrame.NONE;
        session.step(last);
        position++;
        check(position);
    }

    /** The frame to show now. */
    ViewFrame frame(String status) {
        return Frames.of(session, last, status);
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
