package spacetow.level;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Optional;
import org.junit.jupiter.api.Test;
import spacetow.input.FormatException;

/** A scene's optional {@code accuracy} object: the bounds {@code spacetow tune} holds a setting to. */
class SceneAccuracyTest {
    private static SceneDef scene(String accuracy) {
        return SceneFiles.parseScene("s.json", """
                { "format": "crappy-scene", "version": 1, "name": "s",
                  "accuracy": %s }
                """.formatted(accuracy));
    }

    private static String refusal(String accuracy) {
        return assertThrows(FormatException.class, () -> scene(accuracy)).getMessage();
    }

    @Test
    void aSceneWithoutAnAccuracyObjectStatesNone() {
        SceneDef plain = SceneFiles.parseScene("s.json", """
                { "format": "crappy-scene", "version": 1, "name": "s" }
                """);
        assertEquals(Optional.empty(), plain.accuracy());
    }

    @Test
    void bothBoundsAreRead() {
        assertEquals(Optional.of(new AccuracyDef(1e-3, 1e-2)), scene("{ \"position\": 1e-3, \"energy\": 1e-2 }").accuracy());
    }

    @Test
    void anAbsentBoundIsMetByAnything() {
        AccuracyDef onlyPosition = scene("{ \"position\": 0.5 }").accuracy().orElseThrow();
        assertEquals(Double.POSITIVE_INFINITY, onlyPosition.energy());
        assertTrue(onlyPosition.metBy(0.5, 1e300));
    }

    @Test
    void aNegativeOrZeroBoundIsRefusedAtItsValue() {
        assertEquals("s.json:2:45: accuracy.energy must be > 0 but was -1e-2",
                refusal("{ \"position\": 1e-3, \"energy\": -1e-2 }"));
        assertEquals("s.json:2:29: accuracy.position must be > 0 but was 0", refusal("{ \"position\": 0 }"));
    }

    @Test
    void anUnknownKeyIsRefusedWithTheKnownOnes() {
        assertEquals("s.json:2:17: unknown field 'positon' in accuracy, expected one of position, energy",
                refusal("{ \"positon\": 1e-3 }"));
    }

    @Test
    void anEmptyAccuracyObjectIsRefused() {
        assertEquals("s.json:2:15: accuracy must state position, energy or both but was empty", refusal("{}"));
    }
}
