package spacetow.level;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import java.util.List;
import org.junit.jupiter.api.Test;
import spacetow.input.FormatException;

/**
 * The bodies are made into their definitions while the file is parsed, yet the mistake reported is
 * the one a reading of the whole file would give: the file must be JSON within the limits before
 * its meaning is checked, and the top level is checked in its fixed order (format, version, name,
 * world, then bodies) wherever the file writes its fields.
 */
class StreamedBodiesTest {
    private static final String NEGATIVE = "{\"type\":\"dynamic\",\"density\":-1,\"shape\":{\"kind\":\"circle\",\"radius\":0.4}}";
    private static final String PLAIN = "{\"type\":\"dynamic\",\"shape\":{\"kind\":\"circle\",\"radius\":0.4}}";

    private static FormatException refusal(String text) {
        return assertThrows(FormatException.class, () -> SceneFiles.parseScene("s.json", text));
    }

    @Test
    void aWrongVersionAfterTheBodiesIsReportedBeforeTheirMistake() {
        FormatException e = refusal("{\"bodies\":[" + NEGATIVE + "],\"format\":\"crappy-scene\",\"version\":2,\"name\":\"n\"}");
        assertEquals("version must be 1 but was 2", e.detail());
    }

    @Test
    void aWorldMistakeAfterTheBodiesIsReportedBeforeTheirMistake() {
        FormatException e = refusal("{\"format\":\"crappy-scene\",\"version\":1,\"name\":\"n\",\"bodies\":[" + NEGATIVE
                + "],\"world\":{\"deltaT\":0}}");
        assertEquals("world.deltaT must be from 0.000001 to 1 but was 0", e.detail());
    }

    @Test
    void malformedJsonAfterAMistakenBodyIsReportedFirst() {
        String text = "{\"format\":\"crappy-scene\",\"version\":1,\"name\":\"n\",\"bodies\":[" + NEGATIVE + "," + PLAIN
                + "],\"connectors\":[}";
        FormatException e = refusal(text);
        assertEquals(1, e.line());
        assertEquals(text.length(), e.column());
        assertEquals("malformed JSON: ", e.detail().substring(0, "malformed JSON: ".length()));
    }

    @Test
    void aDuplicateFieldInALaterBodyIsReportedBeforeAnEarlierBodysMistake() {
        String twice = "{\"type\":\"dynamic\",\"type\":\"static\",\"shape\":{\"kind\":\"circle\",\"radius\":0.4}}";
        String text = "{\"format\":\"crappy-scene\",\"version\":1,\"name\":\"n\",\"bodies\":[" + NEGATIVE + "," + twice + "]}";
        FormatException e = refusal(text);
        assertEquals("duplicate field 'type', first given at line 1, expected each field once", e.detail());
        assertEquals(text.lastIndexOf("\"type\"") + 1, e.column());
    }

    @Test
    void theFirstMistakenBodyIsTheOneReported() {
        String unnamedTwice = "{\"name\":\"a\",\"type\":\"dynamic\",\"shape\":{\"kind\":\"circle\",\"radius\":0.4}}";
        FormatException e = refusal("{\"format\":\"crappy-scene\",\"version\":1,\"name\":\"n\",\"bodies\":[" + PLAIN + ","
                + NEGATIVE + "," + unnamedTwice + "," + unnamedTwice + "]}");
        assertEquals("bodies[1].density must be >= 0 but was -1", e.detail());
    }

    @Test
    void connectorsWrittenBeforeTheBodiesNameThem() {
        SceneDef scene = SceneFiles.parseScene("s.json", "{\"connectors\":[{\"bodyA\":\"a\",\"bodyB\":\"b\",\"stiffness\":1}],"
                + "\"format\":\"crappy-scene\",\"version\":1,\"name\":\"n\",\"bodies\":["
                + PLAIN.replace("{\"type", "{\"name\":\"a\",\"type") + ","
                + PLAIN.replace("{\"type", "{\"name\":\"b\",\"position\":[2,0],\"type") + "]}");
        assertEquals(List.of("a", "b"), scene.bodies().stream().map(BodyDef::name).toList());
        assertEquals("a", scene.connectors().get(0).bodyA());
    }

    @Test
    void bodiesThatAreNotAnArrayAreRefusedAtTheirValue() {
        FormatException e = refusal("{\"format\":\"crappy-scene\",\"version\":1,\"name\":\"n\",\"bodies\":{}}");
        assertEquals("bodies must be an array but was an object", e.detail());
    }

    @Test
    void tooManyValuesAreReportedBeforeAnEarlierMistakeWithTheWholeCount() {
        StringBuilder text = new StringBuilder("{\"format\":\"crappy-scene\",\"version\":1,\"name\":\"n\",\"bodies\":[");
        text.append("{\"type\":\"dynamic\",\"type\":\"dynamic\",\"shape\":{\"kind\":\"circle\",\"radius\":0.4}}");
        int bodies = NodeParser.MAX_VALUES / 5;
        for (int i = 0; i < bodies; i++) {
            text.append(',').append(PLAIN);
        }
        FormatException e = refusal(text.append("]}").toString());
        // 5 top-level values (root, format, version, name, bodies), 6 in the first body, 5 in each other one
        long count = 5 + 6 + 5L * bodies;
        assertEquals("the file holds " + count + " JSON values, more than the " + NodeParser.MAX_VALUES
                + " a scene or level may hold (this is the first value over)", e.detail());
    }
}
