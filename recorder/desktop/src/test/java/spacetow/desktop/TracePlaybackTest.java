package spacetow.desktop;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import spacetow.trace.Trace;
import spacetow.trace.TraceReader;

class TracePlaybackTest {
    @TempDir
    static Path dir;
    private static Trace trace;

    @BeforeAll
    static void record() throws Exception {
        trace = TraceReader.read(TestTraces.record(1, "level1-crash.txt", 400, 100, dir.resolve("t.mcap")));
    }

    @Test
    void seekingForwardAndBackLandsOnTheRecordedStateEveryTime() {
        TracePlayback playback = new TracePlayback(trace);
        for (long target : List.of(250L, 100L, 399L, 1L, 400L, 37L)) {
            playback.seek(target);
            assertEquals(target, playback.position());
            assertEquals(trace.states().get(target).hash(), playback.frame("").world().stateHash(), "update " + target);
        }
        assertEquals(0, playback.divergedAt());
    }

    @Test
    void steppingBackThroughKeptFramesShowsTheRecordedStates() {
        TracePlayback playback = new TracePlayback(trace);
        playback.seek(400);
        for (long k = 399; k > 400 - TracePlayback.KEPT; k -= 7) {
            playback.seek(k);
            assertEquals(trace.states().get(k).hash(), playback.frame("").world().stateHash(), "update " + k);
            assertEquals(k, playback.frame("").update());
        }
        playback.step();
        assertEquals(trace.states().get(playback.position()).hash(), playback.frame("").world().stateHash());
    }

    /** A branched trace holds only the updates after its parent's: playback starts at its first keyframe and stays in them. */
    @Test
    void aBranchedTracePlaysFromItsFirstKeyframe() throws Exception {
        Path golden = Path.of(System.getProperty("spacetow.repo.root", "..")).resolve("golden/level1-complete-drop.mcap");
        Trace branch = TraceReader.read(golden);
        TracePlayback playback = new TracePlayback(branch);
        assertEquals(branch.parentUpdate(), playback.position());
        for (long target : List.of(1200L, 1001L, 0L, branch.updates())) {
            playback.seek(target);
            long shown = Math.max(branch.parentUpdate(), target);
            assertEquals(shown, playback.position());
            if (shown > branch.parentUpdate()) {
                assertEquals(branch.states().get(shown).hash(), playback.frame("").world().stateHash(), "update " + shown);
            }
        }
        assertEquals(0, playback.divergedAt());
    }

    @Test
    void keyframesAreTheSeekStops() {
        TracePlayback playback = new TracePlayback(trace);
        assertEquals(List.of(100L, 200L, 300L, 400L), playback.keyframes().first(0, 100));
        playback.seek(1000);
        assertEquals(400, playback.position(), "seeking past the end stops at the last update");
    }

    @Test
    void seekingResumesAtTheNearestKeyframeInsteadOfReplayingFromTheStart() {
        TracePlayback playback = new TracePlayback(trace);
        playback.seek(330);
        assertEquals(30, playback.updatesStepped(), "a jump forward starts at keyframe 300");
        assertEquals(trace.states().get(330L).hash(), playback.frame("").world().stateHash());
        playback.seek(40);
        assertEquals(30 + 40, playback.updatesStepped(), "far back, before the first keyframe: from the start");
        playback.seek(399);
        playback.seek(120);
        assertEquals(30 + 40 + 99 + 20, playback.updatesStepped(), "back beyond the kept frames: from keyframe 100");
        for (long k = 120; k <= 400; k += 40) {
            playback.seek(k);
            assertEquals(trace.states().get(k).hash(), playback.frame("").world().stateHash(), "update " + k);
        }
        assertEquals(0, playback.divergedAt());
    }

    @Test
    void framesCarryTheSessionStateTheHudShows() {
        TracePlayback playback = new TracePlayback(trace);
        playback.seek(1);
        ViewFrame first = playback.frame("status");
        assertEquals(1, first.update());
        assertEquals(1, first.levelNumber());
        assertEquals("status", first.status());
        assertEquals("Level 1: The Pit", first.levelTitle());
    }
}
