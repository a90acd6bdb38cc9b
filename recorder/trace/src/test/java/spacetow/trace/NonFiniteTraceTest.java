package spacetow.trace;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import crappy.world.NonFiniteStateException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Map;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * A value that stops being finite inside the simulation never reaches a trace (docs/stability.md):
 * a 1 g disc on a connector with h·√(k/m) = 2.2, just past semi-implicit Euler's bound of 2, grows
 * by about 2.5 per sub-step and overflows after a few updates. The world stops that update before
 * publishing it; the recording fails naming update, body and field, and leaves no file behind.
 */
class NonFiniteTraceTest {
    private static final String SCENE = """
            {
              "format": "crappy-scene", "version": 1, "name": "Connector past its stability bound",
              "world": { "gravity": [0, 0], "deltaT": 0.02, "iterations": 100, "substeps": 2 },
              "bodies": [
                { "name": "anchor", "type": "static", "shape": { "kind": "circle", "radius": 0.01 }, "canCollideWith": 0 },
                { "name": "disc", "type": "dynamic", "position": [1.01, 0],
                  "shape": { "kind": "circle", "radius": 0.017841241161527712 }, "canCollideWith": 0 }
              ],
              "connectors": [
                { "bodyA": "anchor", "bodyB": "disc", "naturalLength": 1.0, "stiffness": 484000 }
              ]
            }
            """;

    @TempDir
    Path dir;

    @Test
    void overflowInsideTheSimulationFailsTheRecordingAndLeavesNoTrace() throws java.io.IOException {
        Path out = dir.resolve("blowup.mcap");
        RunInfo run = Runs.scene("blowup.json", SCENE, Map.of());
        NonFiniteStateException e = assertThrows(NonFiniteStateException.class,
                () -> Recorder.record(run, List.of(), 50, RecordingOptions.defaults(), out));
        assertTrue(e.update() > 1, () -> "expected a few good updates first: " + e.getMessage());
        assertEquals("body", e.owner());
        assertEquals(1, e.id());
        assertTrue(e.getMessage().matches("update \\d+: body 1 field \\w+ became (NaN|-?Infinity) .*"), e.getMessage());
        assertFalse(Files.exists(out), "no trace");
        try (java.util.stream.Stream<Path> left = Files.list(dir)) {
            assertEquals(List.of(), left.toList(), "no partial trace");
        }
    }
}
