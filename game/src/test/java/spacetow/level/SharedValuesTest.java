package spacetow.level;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotSame;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.fasterxml.jackson.core.JsonFactory;
import com.fasterxml.jackson.core.JsonParser;
import com.fasterxml.jackson.core.JsonToken;
import java.io.IOException;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import spacetow.input.FormatException;

/**
 * What the parser and the field reads share between the objects of a file (texts, numbers, field
 * names, the fields asked for) changes nothing a reader sees: the same texts, the same bits, the
 * same fields found and the same expected lists in messages.
 */
class SharedValuesTest {
    @Test
    void equalShortTextsAreOneStringAndLongOnesAreMadeEachTime() {
        SharedTexts texts = new SharedTexts();
        char[] chars = "xcirclecircle".toCharArray();
        String first = texts.of(chars, 1, 6);
        assertEquals("circle", first);
        assertSame(first, texts.of(chars, 7, 6));
        char[] longText = "a".repeat(SharedTexts.MAX_CHARS + 1).toCharArray();
        String made = texts.of(longText, 0, longText.length);
        assertEquals(new String(longText), made);
        assertNotSame(made, texts.of(longText, 0, longText.length));
    }

    @Test
    void aFullTableStillGivesEveryTextRight() {
        SharedTexts texts = new SharedTexts();
        for (int i = 0; i < 3 * SharedTexts.SLOTS; i++) {
            char[] chars = ("t" + i).toCharArray();
            assertEquals("t" + i, texts.of(chars, 0, chars.length));
        }
    }

    @Test
    void sharedNumbersHaveTheBitsTheParserGivesEachTime() throws IOException {
        StringBuilder json = new StringBuilder("[");
        String[] numbers = {"0.4", "-0", "-0.0", "1e400", "-9.81", "0.1", "3", "123456789012345678901234567890",
            "4.9e-324", "2.2250738585072011e-308", "0.30000000000000004"};
        for (int round = 0; round < 3; round++) {
            for (String n : numbers) {
                json.append(n).append(',');
            }
        }
        json.append("0]");
        List<Long> shared = new ArrayList<>();
        List<Long> own = new ArrayList<>();
        SharedNumbers sharing = new SharedNumbers();
        try (JsonParser p = new JsonFactory().createParser(json.toString())) {
            for (JsonToken t = p.nextToken(); t != null; t = p.nextToken()) {
                if (t.isNumeric()) {
                    shared.add(Double.doubleToRawLongBits(sharing.of(p)));
                    own.add(Double.doubleToRawLongBits(p.getDoubleValue()));
                }
            }
        }
        assertEquals(own, shared);
        assertEquals(3 * numbers.length + 1, shared.size());
    }

    @Test
    void objectsWithTheSameNamesShareThemAndFindTheirFields() {
        String body = "{\"type\":\"dynamic\",\"shape\":{\"kind\":\"circle\",\"radius\":0.4}}";
        String many = "{\"a\":1,\"b\":2,\"c\":3,\"d\":4,\"e\":5,\"f\":6,\"g\":7,\"h\":8,\"i\":9,\"j\":10}";
        JsonSource source = new JsonSource("t.json", "[" + body + "," + body + "," + many + "]");
        Node array = new NodeParser(source).parse();
        Node first = array.item(0);
        Node second = array.item(1);
        assertEquals(1, second.find("shape"));
        assertEquals(-1, second.find("density"));
        assertEquals(0.4, second.get("shape").get("radius").number);
        assertEquals(first.fieldCount(), second.fieldCount());
        for (int i = 0; i < first.fieldCount(); i++) {
            assertSame(first.name(i), second.name(i));
        }
        Node large = array.item(2);
        for (int i = 0; i < large.fieldCount(); i++) {
            assertEquals(i, large.find(large.name(i)));
        }
        assertEquals(-1, large.find("k"));
    }

    @Test
    void theFieldsAskedForAreListedInTheOrderFirstAskedWhateverWasAskedOfOtherObjects() {
        ExpectedFields nothing = ExpectedFields.nothing();
        ExpectedFields ab = nothing.with("a").with("b").with("a");
        assertEquals(List.of("a", "b"), ab.names());
        assertSame(ab, nothing.with("a").with("b"));
        assertEquals(List.of("b", "a"), nothing.with("b").with("a").names());
        assertEquals(List.of(), nothing.names());
        assertTrue(ab.contains("b"));
    }

    @Test
    void anUnknownFieldInALaterBodyListsWhatWasAskedOfThatBody() {
        String plain = "{\"type\":\"dynamic\",\"shape\":{\"kind\":\"circle\",\"radius\":0.4}}";
        String typo = "{\"type\":\"static\",\"shape\":{\"kind\":\"box\",\"halfWidth\":1,\"halfHeight\":1,\"radius\":2}}";
        FormatException e = assertThrows(FormatException.class, () -> SceneFiles.parseScene("s.json",
                "{\"format\":\"crappy-scene\",\"version\":1,\"name\":\"n\",\"bodies\":[" + plain + "," + plain + "," + typo + "]}"));
        assertEquals("unknown field 'radius' in bodies[2].shape, expected one of kind, halfWidth, halfHeight, center, angle",
                e.detail());
    }
}
