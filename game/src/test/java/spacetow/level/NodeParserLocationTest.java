package spacetow.level;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import com.fasterxml.jackson.core.JsonFactory;
import com.fasterxml.jackson.core.JsonLocation;
import com.fasterxml.jackson.core.JsonParser;
import com.fasterxml.jackson.core.JsonToken;
import java.io.IOException;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;
import spacetow.input.FormatException;

/**
 * The parser keeps only where each value starts, from Jackson's numbers for the token, and finds a
 * key's place (reading its object again) and a number's text from the file's text when a message
 * needs them: every one of them must be what Jackson's own locations and text say, whatever the
 * line breaks, tabs, escapes, byte-order mark or characters outside the basic plane of the file.
 */
class NodeParserLocationTest {
    /** Files whose keys, colons and values are spread over lines in every way JSON allows. */
    private static final String[] FILES = {
        "{\"a\":1,\"bb\":[2.5,-3e2,{\"c\":true}],\"d\":null,\"e\":\"x\"}",
        "{\n  \"a\" : 1,\n\t\"bb\"\n:\n[2.5,\n-3E+2, {\"c\":\r\nfalse}],\r\"d\"\r\n  :\tnull}",
        "\uFEFF{\"a\":{\"b\\\"q\":0.125, \"\\\\\":7, \"\":-0}}",
        "{\"\uD83D\uDE80\":\"\uD83D\uDE80 ship\",\n\"n\\u00e9\": [1, 2,\n 3], \"z\"  :  {\"y\":\"\\\"\"}}",
        "\r\n\r\n  {\"k\":\r\n\r\n1}",
    };

    @ParameterizedTest
    @ValueSource(ints = {0, 1, 2, 3, 4})
    void valuesAndKeysArePlacedWhereJacksonPlacesThem(int which) throws IOException {
        String text = FILES[which];
        JsonSource source = new JsonSource("t.json", text);
        List<String> ours = new ArrayList<>();
        walk(source, new NodeParser(source).parse(), null, ours);
        assertEquals(jacksons(text), ours);
    }

    @ParameterizedTest
    @ValueSource(ints = {0, 1, 2, 3, 4})
    void anUnknownFieldIsReportedAtItsKey(int which) throws IOException {
        String text = FILES[which];
        JsonSource source = new JsonSource("t.json", text);
        Fields top = Fields.top(source, new NodeParser(source).parse());
        FormatException e = assertThrows(FormatException.class, top::finish);
        String first = jacksons(text).stream().filter(s -> s.startsWith("key ")).findFirst().orElseThrow();
        assertEquals(first, "key " + e.line() + ":" + e.column() + " " + e.detail().split("'")[1]);
    }

    /** Each value and key of the tree in file order, as "value line:column text" or "key line:column name". */
    private static void walk(JsonSource source, Node node, Node asKeyOf, List<String> out) {
        if (asKeyOf != null) {
            String name = asKeyOf.name(indexIn(asKeyOf, node));
            long key = source.keyOf(asKeyOf.offset, asKeyOf.line, asKeyOf.column, name);
            out.add("key " + (int) (key >>> 32) + ":" + (int) key + " " + name);
        }
        out.add("value " + node.line + ":" + node.column + " " + node.text(source));
        if (node.kind == Node.Kind.OBJECT) {
            for (int i = 0; i < node.fieldCount(); i++) {
                walk(source, node.value(i), node, out);
            }
        } else if (node.kind == Node.Kind.ARRAY) {
            for (int i = 0; i < node.size(); i++) {
                walk(source, node.item(i), null, out);
            }
        }
    }

    private static int indexIn(Node object, Node value) {
        for (int i = 0; i < object.fieldCount(); i++) {
            if (object.value(i) == value) {
                return i;
            }
        }
        throw new AssertionError("not a field of its object");
    }

    /** The same list from Jackson's own locations and text. */
    private static List<String> jacksons(String text) throws IOException {
        List<String> out = new ArrayList<>();
        String json = text.startsWith("\uFEFF") ? text.substring(1) : text;
        try (JsonParser p = new JsonFactory().createParser(json)) {
            for (JsonToken t = p.nextToken(); t != null; t = p.nextToken()) {
                if (t == JsonToken.END_OBJECT || t == JsonToken.END_ARRAY) {
                    continue;
                }
                JsonLocation at = p.currentTokenLocation();
                String shown = switch (t) {
                    case START_OBJECT -> "{...}";
                    case START_ARRAY -> "[...]";
                    default -> p.getText();
                };
                out.add((t == JsonToken.FIELD_NAME ? "key " : "value ") + at.getLineNr() + ":" + at.getColumnNr() + " " + shown);
            }
        }
        return out;
    }
}
