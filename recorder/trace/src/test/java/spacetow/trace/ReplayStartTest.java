package spacetow.trace;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.google.protobuf.InvalidProtocolBufferException;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Path;
import java.util.List;
import java.util.Map;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import spacetow.input.InputScript;
import spacetow.mcap.McapRecord;
import spacetow.mcap.Message;
import spacetow.mcap.ReadOptions;
import spacetow.trace.proto.Keyframe;

/**
 * A replay from an update started through the indexes ({@link ReplayStart}, what {@code replay
 * --from} runs) gives what a replay of the whole trace read into memory gives: resumed at the same
 * keyframe, or from the start when the keyframes cannot be restored, or at an earlier keyframe when
 * the one the interval names is missing; the same states compared, the same length, the same
 * refusal of an update outside the trace.
 */
class ReplayStartTest {
    @TempDir
    static Path dir;

    private static Path trace;
    private static long updates;

    @BeforeAll
    static void record() throws IOException {
        Path scriptFile = TraceFiles.script(1, "lose");
        InputScript script = TraceFiles.script(scriptFile);
        trace = dir.resolve("lose.mcap");
        // Flushed often so that the trace has many chunks for the indexes to choose among.
        Recorder.record(Runs.level(1, scriptFile.getFileName().toString(), TraceFiles.read(scriptFile), Map.of(), 1),
                script.frames(), script.size(), RecordingOptions.defaults().withKeyframeEvery(100)
                        .withFlush(16 << 10, 3600), trace);
        updates = TraceReader.read(trace).updates();
    }

    @Test
    void resumesAtTheKeyframeTheWholeTraceResumesAt() throws IOException {
        for (long from : List.of(1L, 2L, 99L, 100L, 101L, 350L, updates / 2, updates - 1, updates)) {
            assertSameAsWholeRead(trace, from, false);
        }
    }

    @Test
    void keyframesThatCannotBeRestoredAreCheckedFromTheStart() throws IOException {
        Path old = dir.resolve("without-session.mcap");
        McapRecordCopy.copy(trace, old, r -> editKeyframe(r, k -> k.toBuilder().clearSession().build()));
        ReplayResult result = assertSameAsWholeRead(old, 350, true);
        assertEquals(0, result.resumedFrom());
    }

    @Test
    void aMissingKeyframeResumesAtTheOneBefore() throws IOException {
        Path gap = dir.resolve("gap.mcap");
        McapRecordCopy.copy(trace, gap, r -> editKeyframe(r, k -> k.getUpdate() == 300 ? null : k));
        assertEquals(200, assertSameAsWholeRead(gap, 350, false).resumedFrom());
    }

    @Test
    void anUpdateOutsideTheTraceIsRefusedAsTheWholeReadRefusesIt() throws IOException {
        for (long from : List.of(0L, updates + 1, updates + 1000)) {
            String whole = assertThrows(IllegalArgumentException.class,
                    () -> new Replayer(TraceReader.read(trace)).replay(from)).getMessage();
            String started = assertThrows(IllegalArgumentException.class, () -> {
                try (ReplayStart start = ReplayStart.open(trace, ReadOptions.defaults(), deltaT -> from)) {
                    start.replay(u -> {
                    });
                }
            }).getMessage();
            assertEquals(whole, started, "from " + from);
        }
    }

    @Test
    void aTimeIsTurnedIntoAnUpdateWithTheTracesSecondsPerUpdate() throws IOException {
        double[] seen = new double[1];
        try (ReplayStart start = ReplayStart.open(trace, ReadOptions.defaults(), deltaT -> {
            seen[0] = deltaT;
            return Math.round(5.0 / deltaT);
        })) {
            assertEquals(TraceReader.read(trace).run().config().deltaT(), seen[0]);
            assertEquals(Math.round(5.0 / seen[0]), start.from());
        }
    }

    private static ReplayResult assertSameAsWholeRead(Path file, long from, boolean fallsBack) throws IOException {
        ReplayResult whole = new Replayer(TraceReader.read(file)).replay(from);
        try (ReplayStart start = ReplayStart.open(file, ReadOptions.defaults(), deltaT -> from)) {
            ReplayResult result = start.replay(u -> {
            });
            String at = file.getFileName() + " from " + from;
            assertEquals(whole.divergence(), result.divergence(), at);
            assertEquals(whole.firstCompared(), result.firstCompared(), at);
            assertEquals(whole.resumedFrom(), result.resumedFrom(), at);
            assertEquals(whole.statesCompared(), result.statesCompared(), at);
            assertEquals(whole.lastUpdate(), result.lastUpdate(), at);
            assertEquals(whole.hashNote(), result.hashNote(), at);
            assertEquals(updates, start.trace().updates(), at);
            assertEquals(fallsBack, start.keyframeNotRestorable(), at);
            if (!fallsBack) {
                assertFalse(result.resumedFrom() == 0 && from > 100, at + " resumed at a keyframe");
            }
            assertTrue(result.matches(), at);
            return result;
        }
    }

    /** A keyframe message as {@code edit} makes it (null: left out); other records as they are. */
    private static McapRecord editKeyframe(McapRecord r, java.util.function.UnaryOperator<Keyframe> edit) {
        if (!(r instanceof Message m) || m.channelId() != TraceChannel.KEYFRAMES.id) {
            return r;
        }
        try {
            Keyframe k = edit.apply(Keyframe.parseFrom(m.data()));
            return k == null ? null : new Message(m.channelId(), m.sequence(), m.logTime(), m.publishTime(), k.toByteArray());
        } catch (InvalidProtocolBufferException e) {
            throw new UncheckedIOException(e);
        }
    }
}
