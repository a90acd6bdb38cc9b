package spacetow.level;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import java.util.Set;
import org.junit.jupiter.api.Test;
import spacetow.input.FormatException;

/**
 * A scene with many bodies is checked body by body in file order and refused at its first mistake,
 * with the place: a repeated name at body 4 stops the reading there, before any later body (here a
 * later body with another mistake) is read or built; one at the last body is found there. The
 * million-body figures (time and memory) are printed by scripts/bench-million-scene.sh.
 */
class LargeSceneRefusalTest {
    private static final String HEAD = "{\"format\":\"crappy-scene\",\"version\":1,\"name\":\"many\","
            + "\"world\":{\"gravity\":[0,-9.81],\"deltaT\":0.02},\"bodies\":[\n";
    private static final String PLAIN = "{\"type\":\"dynamic\",\"shape\":{\"kind\":\"circle\",\"radius\":0.4}}";
    private static final String TWIN = "{\"name\":\"twin\",\"type\":\"dynamic\",\"shape\":{\"kind\":\"circle\",\"radius\":0.4}}";
    /** A body whose density is negative: a mistake of another kind, at a later body. */
    private static final String NEGATIVE = "{\"type\":\"dynamic\",\"density\":-1,\"shape\":{\"kind\":\"circle\",\"radius\":0.4}}";

    /** A scene of {@code count} bodies, one a line from line 2, body {@code i} on line i + 2. */
    private static String scene(int count, Set<Integer> twins, int negative) {
        StringBuilder sb = new StringBuilder(HEAD);
        for (int i = 0; i < count; i++) {
            sb.append(i > 0 ? ",\n" : "").append(twins.contains(i) ? TWIN : i == negative ? NEGATIVE : PLAIN);
        }
        return sb.append("]}\n").toString();
    }

    @Test
    void aRepeatedNameAtBody4IsRefusedThereBeforeAnyLaterBodyIsRead() {
        String text = scene(200_000, Set.of(1, 4, 199_999), 10);
        FormatException e = assertThrows(FormatException.class, () -> SceneFiles.parseScene("many.json", text));
        assertEquals("many.json:6:9: bodies[4].name 'twin' is used by an earlier body, expected unique names",
                e.getMessage());
    }

    @Test
    void aRepeatedNameAtTheLastBodyIsRefusedAtTheLastBody() {
        int count = 200_000;
        String text = scene(count, Set.of(count - 2, count - 1), -1);
        FormatException e = assertThrows(FormatException.class, () -> SceneFiles.parseScene("many.json", text));
        assertEquals("many.json:" + (count + 1) + ":9: bodies[" + (count - 1)
                + "].name 'twin' is used by an earlier body, expected unique names", e.getMessage());
    }

    @Test
    void withoutTheRepeatTheLaterMistakeIsTheOneReported() {
        String text = scene(1_000, Set.of(), 10);
        FormatException e = assertThrows(FormatException.class, () -> SceneFiles.parseScene("many.json", text));
        assertEquals("many.json:12:" + (NEGATIVE.indexOf("-1") + 1) + ": bodies[10].density must be >= 0 but was -1",
                e.getMessage());
    }

    @Test
    void objectsWithManyFieldsStillFindTheirFieldsAndRefuseARepeatedOne() {
        StringBuilder fields = new StringBuilder();
        for (int i = 0; i < 20; i++) {
            fields.append("\"f").append(i).append("\":").append(i).append(',');
        }
        String text = HEAD.replace("\"name\":\"many\",", "\"name\":\"many\",\"extra\":{" + fields + "\"f3\":0},")
                + PLAIN + "]}";
        FormatException e = assertThrows(FormatException.class, () -> SceneFiles.parseScene("many.json", text));
        assertEquals("many.json:1:" + (text.indexOf("\"f3\":0}") + 1)
                + ": duplicate field 'f3', first given at line 1, expected each field once", e.getMessage());
    }
}
