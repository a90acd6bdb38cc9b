package spacetow.level;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.Arguments;
import org.junit.jupiter.params.provider.MethodSource;
import spacetow.input.FormatException;

/**
 * Each kind of mistake in a level or scene file is reported with file, line and column of the bad
 * value, the value as written, and what was expected. Every case edits one spot of a valid level;
 * the expected location is the first character of {@code marker} in the edited text.
 */
class LevelFormatErrorTest {
    static final String VALID = """
            {
              "format": "spacetow-level",
              "version": 1,
              "name": "test level",
              "world": { "gravity": [0, -0.95], "deltaT": 0.02, "iterations": 100, "substeps": 2 },
              "bodies": [
                { "name": "crate", "type": "dynamic", "position": [1, 2],
                  "shape": { "kind": "circle", "radius": 0.3 }, "density": 2, "restitution": 0.5 },
                { "name": "hook", "type": "static",
                  "shape": { "kind": "polygon", "vertices": [[0, 0], [1, 0], [1, 1], [0, 1]] } }
              ],
              "connectors": [
                { "bodyA": "crate", "bodyB": "hook", "stiffness": 100,
                  "truncation": { "rule": "partialTanh", "limit": 150, "safe": 0.75 } }
              ],
              "game": {
                "ship": { "position": [0, 3] },
                "payload": { "position": [2, -7] },
                "finishLine": { "start": [-5, 0], "end": [5, 0] },
                "walls": { "shapes": [ { "kind": "chain", "closed": true, "points": [[-5, -10], [5, -10], [5, 5], [-5, 5]] } ] },
                "background": { "top": "#000000", "bottom": "#102030" },
                "debris": { "maxPieces": 24 },
                "interludes": [ { "id": "a", "region": { "min": [0, 0], "max": [1, 1] }, "lines": ["hello"] } ]
              }
            }
            """;

    @Test
    void theUneditedLevelIsValid() {
        LevelDef level = SceneFiles.parseLevel("levels/test.json", VALID);
        assertEquals("test", level.id());
        assertEquals(2, level.scene().bodies().size());
        assertEquals(4, level.walls().shapes().size());
        assertTrue(Double.isNaN(level.scene().connectors().get(0).naturalLength()));
        assertEquals(new DebrisDef(24), level.debris());
    }

    @Test
    void aDebrisLifetimeIsReadInSeconds() {
        LevelDef level = SceneFiles.parseLevel("levels/test.json", VALID.replace("\"maxPieces\": 24",
                "\"lifetime\": 8.0, \"maxPieces\": 24"));
        assertEquals(new DebrisDef(24, 8.0), level.debris());
        assertEquals(400, level.debris().lifetimeUpdates(0.02));
    }

    @Test
    void aLevelWithoutADebrisBoundKeepsTheDefault() {
        LevelDef level = SceneFiles.parseLevel("levels/test.json", VALID.replace("\"debris\": { \"maxPieces\": 24 },", ""));
        assertEquals(DebrisDef.DEFAULT, level.debris());
        assertEquals(30, level.debris().maxPieces());
    }

    static Stream<Arguments> mistakes() {
        return Stream.of(
                mistake("malformed JSON", "\"version\": 1,", "\"version\": 1,,", ",\n  \"name\"",
                        "malformed JSON: Unexpected character (',' (code 44)): was expecting double-quote to start field name"),
                mistake("unknown field (typo)", "\"density\": 2", "\"desnity\": 2", "\"desnity\"",
                        "unknown field 'desnity' in bodies[0], expected one of name, type, position, angle, velocity,"
                                + " angularVelocity, shape, density, friction, restitution, tags, canCollideWith,"
                                + " intangible, frozenPosition, frozenRotation, mass, inertia, script"),
                mistake("duplicate field", "\"version\": 1,", "\"version\": 1, \"version\": 1,", "\"version\": 1,\n",
                        "duplicate field 'version', first given at line 3, expected each field once"),
                mistake("missing required field", "\"payload\": { \"position\": [2, -7] },", "", "{\n    \"ship\"",
                        "missing field 'payload' in game"),
                mistake("wrong type", "\"iterations\": 100", "\"iterations\": \"100\"", "\"100\"",
                        "world.iterations must be a number but was '100'"),
                mistake("fractional integer", "\"substeps\": 2", "\"substeps\": 2.5", "2.5",
                        "world.substeps must be a whole number but was 2.5"),
                mistake("negative radius", "\"radius\": 0.3", "\"radius\": -0.5", "-0.5",
                        "bodies[0].shape.radius must be > 0 but was -0.5"),
                mistake("polygon with too few vertices", "[[0, 0], [1, 0], [1, 1], [0, 1]]", "[[0, 0], [1, 0]]",
                        "[[0, 0], [1, 0]]", "bodies[1].shape.vertices has 2 vertices, needs at least 3"),
                mistake("concave polygon", "[[0, 0], [1, 0], [1, 1], [0, 1]]", "[[0, 0], [1, 0], [0.2, 0.2], [0, 1]]",
                        "[[0, 0], [1, 0], [0.2",
                        "bodies[1].shape.vertices is concave at vertex 2, expected a convex polygon (split it into convex parts)"),
                mistake("collinear polygon", "[[0, 0], [1, 0], [1, 1], [0, 1]]", "[[0, 0], [1, 0], [2, 0], [0, 1]]",
                        "[[0, 0], [1, 0], [2",
                        "bodies[1].shape.vertices has collinear vertices around vertex 1, expected a strict turn at each vertex"),
                mistake("infinite number", "\"position\": [1, 2]", "\"position\": [1e400, 2]", "1e400",
                        "bodies[0].position[0] must be a finite number but was 1e400"),
                mistake("point with three numbers", "\"position\": [1, 2]", "\"position\": [1, 2, 3]", "[1, 2, 3]",
                        "bodies[0].position must be a point [x, y] but was an array of 3"),
                mistake("unknown body type", "\"type\": \"dynamic\"", "\"type\": \"dinamic\"", "\"dinamic\"",
                        "bodies[0].type must be one of static, dynamic, kinematic but was 'dinamic'"),
                mistake("unknown shape kind", "\"kind\": \"circle\"", "\"kind\": \"cirle\"", "\"cirle\"",
                        "bodies[0].shape.kind must be one of circle, edge, line, polygon, box but was 'cirle'"),
                mistake("restitution out of range", "\"restitution\": 0.5", "\"restitution\": 1.5", "1.5",
                        "bodies[0].restitution must be from 0 to 1 but was 1.5"),
                mistake("dynamic body without mass", "\"density\": 2", "\"density\": 0", "0, \"rest",
                        "bodies[0].density of a dynamic body must be > 0 but was 0"),
                mistake("duplicate body name", "\"name\": \"hook\"", "\"name\": \"crate\"", "\"crate\", \"type\": \"static\"",
                        "bodies[1].name 'crate' is used by an earlier body, expected unique names"),
                mistake("connector to a missing body", "\"bodyB\": \"hook\"", "\"bodyB\": \"hok\"", "\"hok\"",
                        "connectors[0].bodyB names no body: 'hok', expected one of 'crate', 'hook'"),
                mistake("bad truncation rule", "\"rule\": \"partialTanh\"", "\"rule\": \"partial\"", "\"partial\"",
                        "connectors[0].truncation.rule must be one of none, zero, standard, tanh, partial-tanh but was 'partial'"),
                mistake("safe proportion out of range", "\"safe\": 0.75", "\"safe\": 1.75", "1.75",
                        "connectors[0].truncation.safe must be > 0 and < 1 but was 1.75"),
                mistake("zero deltaT", "\"deltaT\": 0.02", "\"deltaT\": 0", "0, \"it",
                        "world.deltaT must be from 0.000001 to 1 but was 0"),
                mistake("zero-length finish line", "\"end\": [5, 0]", "\"end\": [-5, 0]", "[-5, 0] }",
                        "game.finishLine.end must differ from start [-5.0, 0.0], expected a segment of non-zero length"),
                mistake("chain with repeated point", "[[-5, -10], [5, -10]", "[[-5, -10], [-5, -10]", "[[-5, -10], [-5",
                        "game.walls.shapes[0].points has coincident points 0 and 1, expected each edge to have non-zero length"),
                mistake("chain outside walls", "\"kind\": \"circle\"", "\"kind\": \"chain\"", "\"chain\"",
                        "bodies[0].shape.kind 'chain' is only allowed in game.walls.shapes, expected circle, edge, line, polygon or box"),
                mistake("bad colour", "\"#102030\"", "\"#10203\"", "\"#10203\"",
                        "game.background.bottom must be a colour '#rrggbb' but was '#10203'"),
                mistake("negative debris bound", "\"maxPieces\": 24", "\"maxPieces\": -1", "-1 }",
                        "game.debris.maxPieces must be from 0 to 10000 but was -1"),
                mistake("fractional debris bound", "\"maxPieces\": 24", "\"maxPieces\": 2.5", "2.5",
                        "game.debris.maxPieces must be a whole number but was 2.5"),
                mistake("debris bound too large", "\"maxPieces\": 24", "\"maxPieces\": 20000", "20000",
                        "game.debris.maxPieces must be from 0 to 10000 but was 20000"),
                mistake("unknown debris field", "\"maxPieces\": 24", "\"lifespan\": 24", "\"lifespan\"",
                        "unknown field 'lifespan' in game.debris, expected one of maxPieces, lifetime"),
                mistake("zero debris lifetime", "\"maxPieces\": 24", "\"lifetime\": 0", "0 }",
                        "game.debris.lifetime must be > 0 and at most 86400.0 (seconds) but was 0"),
                mistake("debris lifetime not a number", "\"maxPieces\": 24", "\"lifetime\": \"8s\"", "\"8s\"",
                        "game.debris.lifetime must be a number but was '8s'"),
                mistake("inverted interlude region", "\"max\": [1, 1]", "\"max\": [1, -1]", "[1, -1]",
                        "game.interludes[0].region.max must be above and right of min [0.0, 0.0] but was [1.0, -1.0]"),
                mistake("wrong format name", "\"spacetow-level\"", "\"spacetow-levle\"", "\"spacetow-levle\"",
                        "format must be 'crappy-scene' or 'spacetow-level' but was 'spacetow-levle'"),
                mistake("unsupported version", "\"version\": 1,", "\"version\": 2,", "2,",
                        "version must be 1 but was 2"),
                mistake("unknown integrator", "\"substeps\": 2 }", "\"substeps\": 2, \"integrator\": \"verlet\" }", "\"verlet\"",
                        "world.integrator must be one of semi-implicit-euler, improved-euler, rk4 but was 'verlet'"),
                mistake("unknown impulse timing", "\"substeps\": 2 }",
                        "\"substeps\": 2, \"contacts\": { \"impulseTiming\": \"soon\" } }", "\"soon\"",
                        "world.contacts.impulseTiming must be one of next-iteration, this-iteration but was 'soon'"),
                mistake("no velocity passes", "\"substeps\": 2 }",
                        "\"substeps\": 2, \"contacts\": { \"velocityPasses\": 0 } }", "0 } }",
                        "world.contacts.velocityPasses must be from 1 to 1000 but was 0"),
                mistake("negative position passes", "\"substeps\": 2 }",
                        "\"substeps\": 2, \"contacts\": { \"positionPasses\": -1 } }", "-1 } }",
                        "world.contacts.positionPasses must be from 0 to 1000 but was -1"),
                mistake("fractional passes", "\"substeps\": 2 }",
                        "\"substeps\": 2, \"contacts\": { \"velocityPasses\": 2.5 } }", "2.5 } }",
                        "world.contacts.velocityPasses must be a whole number but was 2.5"),
                mistake("unknown contacts field", "\"substeps\": 2 }",
                        "\"substeps\": 2, \"contacts\": { \"passes\": 3 } }", "\"passes\"",
                        "unknown field 'passes' in world.contacts, expected one of velocityPasses, positionPasses,"
                                + " impulseTiming, softStep, contactHertz, contactDampingRatio, pushOutSpeed, relax"),
                mistake("soft step not a boolean", "\"substeps\": 2 }",
                        "\"substeps\": 2, \"contacts\": { \"softStep\": 1 } }", "1 } }",
                        "world.contacts.softStep must be true or false but was 1"),
                mistake("no contact frequency", "\"substeps\": 2 }",
                        "\"substeps\": 2, \"contacts\": { \"softStep\": true, \"contactHertz\": 0 } }", "0 } }",
                        "world.contacts.contactHertz must be > 0 but was 0"),
                mistake("contacts not an object", "\"substeps\": 2 }",
                        "\"substeps\": 2, \"contacts\": 8 }", "8 }",
                        "world.contacts must be an object but was a number"),
                mistake("sleep enabled not a boolean", "\"substeps\": 2 }",
                        "\"substeps\": 2, \"sleep\": { \"enabled\": \"yes\" } }", "\"yes\"",
                        "world.sleep.enabled must be true or false but was 'yes'"),
                mistake("negative sleep linear tolerance", "\"substeps\": 2 }",
                        "\"substeps\": 2, \"sleep\": { \"linearTolerance\": -0.01 } }", "-0.01",
                        "world.sleep.linearTolerance must be >= 0 but was -0.01"),
                mistake("negative sleep angular tolerance", "\"substeps\": 2 }",
                        "\"substeps\": 2, \"sleep\": { \"angularTolerance\": -1 } }", "-1 } }",
                        "world.sleep.angularTolerance must be >= 0 but was -1"),
                mistake("zero time to sleep", "\"substeps\": 2 }",
                        "\"substeps\": 2, \"sleep\": { \"timeToSleep\": 0 } }", "0 } }",
                        "world.sleep.timeToSleep must be > 0 but was 0"),
                mistake("time to sleep not a number", "\"substeps\": 2 }",
                        "\"substeps\": 2, \"sleep\": { \"timeToSleep\": \"1s\" } }", "\"1s\"",
                        "world.sleep.timeToSleep must be a number but was '1s'"),
                mistake("unknown sleep field", "\"substeps\": 2 }",
                        "\"substeps\": 2, \"sleep\": { \"on\": true } }", "\"on\"",
                        "unknown field 'on' in world.sleep, expected one of enabled, linearTolerance,"
                                + " angularTolerance, timeToSleep"),
                mistake("sleep not an object", "\"substeps\": 2 }",
                        "\"substeps\": 2, \"sleep\": true }", "true }",
                        "world.sleep must be an object but was true or false"),
                mistake("mass overflows", "\"radius\": 0.3 }, \"density\": 2", "\"radius\": 2 }, \"density\": 1e308", "1e308",
                        "bodies[0].density 1e308 gives a mass or moment of inertia that is not a finite number, expected"
                                + " both below " + Double.MAX_VALUE + " (a smaller density or shape)"),
                mistake("inertia overflows", "\"radius\": 0.3 }, \"density\": 2", "\"radius\": 1e100 }, \"density\": 1e-80",
                        "1e-80", "bodies[0].density 1e-80 gives a mass or moment of inertia that is not a finite number,"
                                + " expected both below " + Double.MAX_VALUE + " (a smaller density or shape)"),
                mistake("default density, huge shape", "\"radius\": 0.3 }, \"density\": 2", "\"radius\": 1e160 }",
                        "{ \"kind\": \"circle\", \"radius\": 1e160", "the default density 1 and bodies[0].shape gives a mass"
                                + " or moment of inertia that is not a finite number, expected both below " + Double.MAX_VALUE
                                + " (a smaller density or shape)"),
                mistake("kinetic energy overflows", "\"position\": [1, 2],", "\"position\": [1, 2], \"velocity\": [1e155, 0],",
                        "[1e155, 0]", "bodies[0].velocity gives a kinetic energy that is not a finite number with mass"
                                + " 0.5654866776461628, expected a finite one (a smaller speed or mass)"),
                mistake("long type echoed cut", "\"type\": \"static\"", "\"type\": \"" + "s".repeat(5000) + "\"", "\"sss",
                        "bodies[1].type must be one of static, dynamic, kinematic but was '" + "s".repeat(100)
                                + "... (5000 characters)'"),
                mistake("trailing content", "\n}\n", "\n}\n[1]\n", "[1]",
                        "unexpected content after the end of the JSON document"));
    }

    private static Arguments mistake(String kind, String from, String to, String marker, String detail) {
        return Arguments.of(kind, from, to, marker, detail);
    }

    @ParameterizedTest(name = "{0}")
    @MethodSource("mistakes")
    void mistakeIsLocated(String kind, String from, String to, String marker, String detail) {
        assertTrue(VALID.contains(from), "test case does not apply: " + from);
        String text = replaceFirst(VALID, from, to);
        FormatException e = assertThrows(FormatException.class, () -> SceneFiles.parseLevel("levels/test.json", text));
        int at = text.indexOf(marker);
        assertEquals(detail, e.detail(), kind);
        assertEquals(lineOf(text, at), e.line(), kind + ": line");
        assertEquals(columnOf(text, at), e.column(), kind + ": column");
        assertTrue(e.getMessage().startsWith("levels/test.json:" + e.line() + ":" + e.column() + ": "), e.getMessage());
    }

    @Test
    void sceneReaderRejectsAGameOnlyFormatForLevels() {
        String scene = VALID.replace("\"spacetow-level\"", "\"crappy-scene\"");
        FormatException e = assertThrows(FormatException.class, () -> SceneFiles.parseLevel("s.json", scene));
        assertEquals("format must be 'spacetow-level' for a level but was 'crappy-scene'", e.detail());
        assertEquals(2, e.line());
    }

    @Test
    void plainSceneRejectsAGameSection() {
        String scene = VALID.replace("\"spacetow-level\"", "\"crappy-scene\"");
        FormatException e = assertThrows(FormatException.class, () -> SceneFiles.parseScene("s.json", scene));
        assertTrue(e.detail().startsWith("unknown field 'game' in the top level, expected one of format, version,"),
                e.detail());
    }

    @Test
    void byteOrderMarkIsAccepted() {
        assertEquals("test", SceneFiles.parseLevel("levels/test.json", "\uFEFF" + VALID).id());
    }

    @Test
    void emptyFileIsReported() {
        FormatException e = assertThrows(FormatException.class, () -> SceneFiles.parseScene("e.json", "  \n"));
        assertEquals("e.json:1:1: file is empty, expected a JSON object", e.getMessage());
    }

    private static String replaceFirst(String text, String from, String to) {
        int i = text.indexOf(from);
        return text.substring(0, i) + to + text.substring(i + from.length());
    }

    private static int lineOf(String text, int index) {
        int line = 1;
        for (int i = 0; i < index; i++) {
            if (text.charAt(i) == '\n') {
                line++;
            }
        }
        return line;
    }

    private static int columnOf(String text, int index) {
        return index - text.lastIndexOf('\n', index - 1);
    }
}
