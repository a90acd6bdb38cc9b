package spacetow.level;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import crappy.dynamics.Body;
import crappy.dynamics.Joint;
import crappy.dynamics.JointKind;
import java.io.IOException;
import java.nio.file.Path;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.Arguments;
import org.junit.jupiter.params.provider.MethodSource;
import spacetow.input.FormatException;

/**
 * Joints, mass and inertia overrides and scripted bodies in scene files: the shipped
 * {@code fixtures/scenes/joints.json} builds every kind, and each mistake is reported at its value
 * with what was expected.
 */
class JointSceneTest {
    static final String VALID = """
            {
              "format": "crappy-scene",
              "version": 1,
              "name": "joints",
              "bodies": [
                { "name": "pivot", "type": "static", "shape": { "kind": "circle", "radius": 0.1 } },
                { "name": "bob", "type": "dynamic", "position": [1, 0], "shape": { "kind": "circle", "radius": 0.2 }, "mass": 3 },
                { "name": "lift", "type": "kinematic", "shape": { "kind": "box", "halfWidth": 1, "halfHeight": 0.1 },
                  "script": { "waypoints": [ { "time": 1, "position": [0, 2] }, { "time": 2, "position": [0, 0] } ] } }
              ],
              "joints": [
                { "kind": "revolute", "bodyA": "pivot", "bodyB": "bob", "anchor": [0, 0], "limits": { "lower": -1, "upper": 1 } },
                { "kind": "distance", "bodyA": "lift", "bodyB": "bob", "anchorB": [0, 0], "frequency": 2 }
              ]
            }
            """;

    @Test
    void theShippedJointsSceneBuildsEveryKind() throws IOException {
        SceneDef scene = SceneFiles.readScene(Path.of(System.getProperty("spacetow.repo.root", ".."), "fixtures",
                "scenes", "joints.json"));
        SceneBuilder.BuiltScene built = SceneBuilder.build(scene);
        built.world().update();
        assertEquals(6, built.world().joints().size());
        assertEquals(JointKind.DISTANCE, built.joints().get(0).kind());
        assertEquals(JointKind.WELD, built.joints().get(4).kind());
        assertEquals(2.0, built.named().get("bob").mass(), 0.0);
        assertEquals(0.1875, built.named().get("link1").inertia(), 0.0);
    }

    @Test
    void overridesAndScriptsReachTheEngine() {
        SceneBuilder.BuiltScene built = SceneBuilder.build(SceneFiles.parseScene("j.json", VALID));
        Body bob = built.named().get("bob");
        assertEquals(3.0, bob.mass(), 0.0);
        // the inertia scales with the mass override: a disc of that mass, m·r²/2
        assertEquals(3.0 * 0.2 * 0.2 / 2.0, bob.inertia(), 1e-15);
        Body lift = built.named().get("lift");
        for (int u = 0; u < 50; u++) {
            built.world().update();
        }
        assertEquals(2.0, lift.positionY(), 0.0, "on its waypoint at t = 1 s");
        for (Joint j : built.joints()) {
            assertTrue(j.isInWorld());
        }
    }

    static Stream<Arguments> mistakes() {
        return Stream.of(
                mistake("unknown joint kind", "\"kind\": \"revolute\"", "\"kind\": \"hinge\"", "\"hinge\"",
                        "joints[0].kind must be one of revolute, distance, weld but was 'hinge'"),
                mistake("joint to a missing body", "\"bodyB\": \"bob\", \"anchor\"", "\"bodyB\": \"bobb\", \"anchor\"",
                        "\"bobb\"", "joints[0].bodyB names no body: 'bobb', expected one of 'pivot', 'bob', 'lift'"),
                mistake("joint between bodies that cannot move", "\"bodyB\": \"bob\", \"anchor\"",
                        "\"bodyB\": \"lift\", \"anchor\"", "\"lift\", \"anchor\"",
                        "joints[0].bodyB 'lift' and bodyA 'pivot' are both static or kinematic, expected at least one dynamic body"),
                mistake("inverted limits", "\"upper\": 1", "\"upper\": -2", "-2",
                        "joints[0].limits.upper must be >= lower -1.0 but was -2.0"),
                mistake("revolute joint without anchor", ", \"anchor\": [0, 0]", "", "{ \"kind\": \"revolute\"",
                        "missing field 'anchor' in joints[0]"),
                mistake("negative frequency", "\"frequency\": 2", "\"frequency\": -2", "-2",
                        "joints[1].frequency must be >= 0 but was -2"),
                mistake("unknown joint field", "\"frequency\": 2", "\"stiffness\": 2", "\"stiffness\"",
                        "unknown field 'stiffness' in joints[1], expected one of kind, bodyA, bodyB, anchorA, anchorB,"
                                + " length, frequency, dampingRatio, collide"),
                mistake("zero mass", "\"mass\": 3", "\"mass\": 0", "0 },",
                        "bodies[1].mass must be > 0 but was 0"),
                mistake("mass on a static body", "\"radius\": 0.1 } }", "\"radius\": 0.1 }, \"mass\": 1 }", "1 },\n",
                        "bodies[0] is static, so it cannot have a mass or inertia"),
                mistake("script on a dynamic body", "\"mass\": 3", "\"mass\": 3, \"script\": { \"waypoints\": [] }",
                        "{ \"waypoints\": [] }", "bodies[1].script is only for kinematic bodies but bodies[1] is dynamic"),
                mistake("waypoints out of order", "\"time\": 2", "\"time\": 0.5", "0.5",
                        "bodies[2].script.waypoints[1].time must be after 1.0 (the waypoint before) but was 0.5"),
                mistake("script with both forms", "\"script\": { \"waypoints\"",
                        "\"script\": { \"velocities\": [], \"waypoints\"", "{ \"velocities\"",
                        "bodies[2].script must give exactly one of velocities and waypoints but gave both"),
                mistake("zero-length velocity segment", "\"script\": { \"waypoints\": [ { \"time\": 1, \"position\": [0, 2] }, { \"time\": 2, \"position\": [0, 0] } ] }",
                        "\"script\": { \"velocities\": [ { \"duration\": 0, \"velocity\": [1, 0] } ] }", "0, \"velocity\"",
                        "bodies[2].script.velocities[0].duration must be > 0 but was 0"));
    }

    @ParameterizedTest(name = "{0}")
    @MethodSource("mistakes")
    void eachMistakeIsReportedAtItsValue(String what, String original, String replacement, String marker,
            String message) {
        assertTrue(VALID.contains(original), "case '" + what + "' must edit the valid scene");
        String text = VALID.replace(original, replacement);
        int at = text.indexOf(marker);
        assertTrue(at >= 0, "marker of '" + what + "' not found");
        int line = 1 + (int) text.substring(0, at).chars().filter(c -> c == '\n').count();
        int column = at - text.lastIndexOf('\n', at - 1);
        FormatException e = assertThrows(FormatException.class, () -> SceneFiles.parseScene("j.json", text));
        assertEquals("j.json:" + line + ":" + column + ": " + message, e.getMessage());
    }

    private static Arguments mistake(String what, String original, String replacement, String marker, String message) {
        return Arguments.of(what, original, replacement, marker, message);
    }
}
