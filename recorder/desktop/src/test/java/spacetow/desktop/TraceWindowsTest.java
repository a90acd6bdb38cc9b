package spacetow.desktop;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Map;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import spacetow.input.InputScript;
import spacetow.mcap.ChunkIndex;
import spacetow.mcap.McapIndexedReader;
import spacetow.mcap.ReadOptions;
import spacetow.trace.Recorder;
import spacetow.trace.RecordingOptions;
import spacetow.trace.Runs;
import spacetow.trace.Trace;
import spacetow.trace.TraceFormat;
import spacetow.trace.TraceReader;

/**
 * The viewer's seek reads only the chunks of the window it lands in: level 1 played to its end
 * (1889 updates, a keyframe every 100, chunks of about 2 KiB, so well over a hundred of them) is
 * opened, and each seek reads (by the reader's count of chunks read) at most the chunks holding
 * the updates from its keyframe to the next and those holding the scene, a small part of the file,
 * and lands on the recorded state.
 */
class TraceWindowsTest {
    private static final int KEYFRAME_EVERY = 100;
    @TempDir
    static Path dir;
    private static Path file;
    private static Trace whole;

    @BeforeAll
    static void record() throws IOException {
        String name = "level1-complete.txt";
        String text = Files.readString(TestTraces.fixture(name));
        InputScript input = InputScript.parse(name, text);
        file = dir.resolve("l1.mcap");
        Recorder.record(Runs.level(1, name, text, Map.of(), 0), input.frames(), input.size(),
                RecordingOptions.defaults().withKeyframeEvery(KEYFRAME_EVERY).withFlush(2048, 1.0), file);
        whole = TraceReader.read(file);
    }

    @Test
    void aSeekReadsOnlyTheChunksOfItsWindowAndLandsOnTheRecordedState() throws IOException {
        McapIndexedReader reader = McapIndexedReader.open(file);
        List<ChunkIndex> chunks = reader.summary().chunkIndexes();
        try (TraceWindows windows = TraceWindows.open(reader)) {
            assertTrue(chunks.size() > 100, chunks.size() + " chunks");
            assertEquals(whole.updates(), windows.length());
            assertEquals(List.copyOf(whole.keyframes().navigableKeySet()), windows.keyframes().first(0, 1000));
            assertEquals(Timeline.marks(whole.events()), windows.marks());
            TracePlayback playback = new TracePlayback(windows);
            for (long target : List.of(1250L, 340L, 1888L, 777L)) {
                long before = reader.chunksRead();
                playback.seek(target);
                long read = reader.chunksRead() - before;
                assertEquals(whole.states().get(target).hash(), playback.frame("").world().stateHash(), "update " + target);
                long keyframe = target / KEYFRAME_EVERY * KEYFRAME_EVERY;
                int window = chunksBetween(chunks, windows, keyframe, keyframe + KEYFRAME_EVERY + 1)
                        + chunksBetween(chunks, windows, 0, 1);
                assertTrue(read <= window, "seek to " + target + " read " + read + " chunks, its window and the scene are"
                        + " in " + window);
                assertTrue(read * 10 < chunks.size(), "seek to " + target + " read " + read + " of " + chunks.size()
                        + " chunks");
            }
            assertEquals(0, playback.divergedAt());
        }
    }

    /** How many chunks hold messages logged from the start of update {@code first} to before update {@code end}. */
    private static int chunksBetween(List<ChunkIndex> chunks, TraceWindows windows, long first, long end) {
        double deltaT = windows.run().config().deltaT();
        long from = TraceFormat.logTime(first, deltaT);
        long to = TraceFormat.logTime(end, deltaT);
        int n = 0;
        for (ChunkIndex chunk : chunks) {
            if (chunk.messageStartTime() < to && chunk.messageEndTime() >= from) {
                n++;
            }
        }
        return n;
    }

    @Test
    void aTraceWithoutKeyframesIsReadInWindowsAndStillPlays() throws IOException {
        String name = "level1-crash.txt";
        String text = Files.readString(TestTraces.fixture(name));
        InputScript input = InputScript.parse(name, text);
        Path bare = dir.resolve("bare.mcap");
        Recorder.record(Runs.level(1, name, text, Map.of(), 0), input.frames(), input.size(),
                RecordingOptions.defaults().withKeyframeEvery(0), bare);
        Trace all = TraceReader.read(bare);
        try (TraceWindows windows = TraceWindows.open(bare, ReadOptions.defaults())) {
            assertEquals(all.updates(), windows.length());
            TracePlayback playback = new TracePlayback(windows);
            playback.seek(all.updates() / 2);
            assertEquals(all.states().get(all.updates() / 2).hash(), playback.frame("").world().stateHash());
        }
    }

    /**
     * The goldens are written as one chunk without message indexes: each window is read from that
     * chunk, and every seek (forward, back, to the end) lands on the recorded state.
     */
    @Test
    void anUnindexedGoldenPlaysAWindowAtATime() throws IOException {
        Path golden = Path.of(System.getProperty("spacetow.repo.root", "..")).resolve("golden/level1-complete.mcap");
        Trace all = TraceReader.read(golden);
        try (TraceWindows windows = TraceWindows.open(golden, ReadOptions.defaults())) {
            assertEquals(all.updates(), windows.length());
            assertEquals(Timeline.marks(all.events()), windows.marks());
            TracePlayback playback = new TracePlayback(windows);
            for (long target : List.of(1200L, 3L, all.updates(), 501L, 499L)) {
                playback.seek(target);
                assertEquals(all.states().get(target).hash(), playback.frame("").world().stateHash(), "update " + target);
            }
            assertEquals(0, playback.divergedAt());
        }
    }

    /**
     * A trace declaring a keyframe every update: its keyframes are answered from the interval,
     * exactly those the file holds, and a seek lands on the recorded state.
     */
    @Test
    void aKeyframeEveryUpdateIsAnsweredFromTheIntervalAndSeeksLandOnTheRecordedState() throws IOException {
        String name = "level1-complete.txt";
        String text = Files.readString(TestTraces.fixture(name));
        InputScript input = InputScript.parse(name, text);
        Path dense = dir.resolve("every-update.mcap");
        Recorder.record(Runs.level(1, name, text, Map.of(), 0), input.frames(), 300,
                RecordingOptions.defaults().withKeyframeEvery(1), dense);
        Trace all = TraceReader.read(dense);
        try (TraceWindows windows = TraceWindows.open(dense, ReadOptions.defaults())) {
            assertEquals(List.copyOf(all.keyframes().navigableKeySet()), windows.keyframes().first(0, 1000));
            TracePlayback playback = new TracePlayback(windows);
            for (long target : List.of(250L, 17L, 300L)) {
                playback.seek(target);
                assertEquals(all.states().get(target).hash(), playback.frame("").world().stateHash(), "update " + target);
            }
            assertEquals(0, playback.divergedAt());
        }
    }
}
