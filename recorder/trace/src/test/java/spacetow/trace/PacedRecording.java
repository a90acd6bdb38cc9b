package spacetow.trace;

import java.io.IOException;
import java.io.OutputStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import spacetow.game.GameEvent;
import spacetow.input.InputFrame;

/**
 * A recording for {@link KilledRecordingProcessTest} to kill: the pendulum recorded in format 2 to
 * {@code args[0]}, one update every 2 ms of wall time (so it lasts long enough to be killed at
 * 8 s), printing {@code done K T} each time the messages of updates 1..K have been handed to the
 * writer, T being {@link System#nanoTime()} (the same clock in every process of the machine).
 */
final class PacedRecording {
    private static final long UPDATES = 20_000;

    private PacedRecording() {
    }

    public static void main(String[] args) throws IOException {
        RunInfo run = TraceFiles.pendulum();
        Simulation paced = new Paced(Simulations.build(run));
        try (OutputStream out = Files.newOutputStream(Path.of(args[0]))) {
            Recorder.record(paced, run, List.of(), UPDATES, RecordingOptions.defaults(), out);
        }
    }

    private static final class Paced extends ForwardingSimulation {
        private long updates;

        Paced(Simulation inner) {
            super(inner);
        }

        @Override
        public List<GameEvent> step(InputFrame frame) {
            // Called for update k once every message of update k - 1 is with the writer.
            System.out.println("done " + updates + " " + System.nanoTime());
            System.out.flush();
            try {
                Thread.sleep(2);
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
            }
            updates++;
            return inner.step(frame);
        }
    }
}
