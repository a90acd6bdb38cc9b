package spacetow.level;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import org.junit.jupiter.api.Test;
import spacetow.input.FormatException;

/**
 * A box whose corners coincide once rounded to doubles (tiny beside its distance from the origin)
 * is a format error at the box, found by fuzzing: it used to pass the loader and be refused by
 * the engine with an IllegalArgumentException.
 */
class DegenerateBoxTest {
    private static String scene(String box) {
        return """
                { "format": "crappy-scene", "version": 1, "name": "box",
                  "bodies": [ { "name": "b", "type": "static", "shape": %s } ] }
                """.formatted(box);
    }

    @Test
    void aBoxTooSmallForItsDistanceFromTheOriginIsAFormatError() {
        FormatException e = assertThrows(FormatException.class, () -> SceneFiles.parseScene("box.json",
                scene("{ \"kind\": \"box\", \"halfWidth\": 1, \"halfHeight\": 0.25, \"center\": [1e20, 0] }")));
        assertEquals("box.json:2:87: bodies[0].shape.halfWidth 1.0 and halfHeight 0.25 at center [1.0E20, 0.0] give a box"
                + " that has coincident vertices 0 and 1 in double precision, expected a box whose corners stay distinct",
                e.getMessage());
    }

    @Test
    void aBoxOfSubnormalHeightIsAFormatError() {
        assertThrows(FormatException.class, () -> SceneFiles.parseScene("box.json",
                scene("{ \"kind\": \"box\", \"halfWidth\": 1, \"halfHeight\": 1e-320 }")));
    }
}
