package spacetow.trace;

import crappy.world.WorldSnapshot;
import crappy.world.WorldState;
import java.io.Closeable;
import java.io.IOException;
import java.io.OutputStream;
import java.util.Optional;
import spacetow.game.GameEvent;
import spacetow.game.SessionState;
import spacetow.input.InputFrame;

/**
 * What a recording writes, update by update, whatever the format: {@link Recorder} calls these
 * in the order of docs/trace-format.md (the scene after update 1; per update the input, the
 * events, the state, a keyframe, then {@link #endUpdate}).
 */
interface TraceOutput extends Closeable {
    /** Opens the stream a trace is written to, on whichever thread the writer writes from. */
    interface Target {
        OutputStream open() throws IOException;
    }

    /**
     * Returns once the file's opening records (header, metadata, schemas, channels, the scene
     * file) are written and flushed, which a writer may do on a thread of its own: called before
     * the first update is simulated, so that a crash from then on leaves them in the file.
     */
    default void awaitOpened() throws IOException {
    }

    /** The {@code /scene} message (log time 0) and, with Foxglove on, the level's static outline. */
    void writeScene(RunInfo run, WorldSnapshot first, Simulation simulation) throws IOException;

    /** As above, of the simulation just after {@code update}: a writer may read its bodies without a snapshot. */
    default void writeScene(RunInfo run, long update, Simulation simulation) throws IOException {
        writeScene(run, simulation.snapshot(), simulation);
    }

    void writeInput(long update, InputFrame frame) throws IOException;

    void writeEvent(long update, GameEvent event) throws IOException;

    /** The {@code /state} message: every dynamic and kinematic body of {@code snapshot}, in id order. */
    void writeState(long update, WorldSnapshot snapshot, long hash, Simulation simulation) throws IOException;

    /**
     * The {@code /state} message of the update {@code simulation} has just done, with its
     * {@code hash}: as {@link #writeState(long, WorldSnapshot, long, Simulation)} of its snapshot,
     * which a writer may read more cheaply ({@link Simulation#readBodies}).
     */
    default void writeState(long update, long hash, Simulation simulation) throws IOException {
        writeState(update, simulation.snapshot(), hash, simulation);
    }

    /**
     * The {@code /contacts} message of an update (recordings with contacts only) and, with Foxglove
     * on, its arrows: the contact points of the simulation's last update.
     */
    void writeContacts(long update, Simulation simulation) throws IOException;

    /** A {@code /keyframes} message: the engine state and, for a game, the session's own state. */
    void writeKeyframe(long update, WorldState state, Optional<SessionState> session) throws IOException;

    /** End of an update's messages. */
    void endUpdate(long update) throws IOException;

    /** Completes the file: last chunk, summary, footer. */
    void finish() throws IOException;
}
