package spacetow.trace;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.google.protobuf.Descriptors.Descriptor;
import com.google.protobuf.Descriptors.FieldDescriptor;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.TreeMap;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.EnumSource;
import org.junit.jupiter.params.provider.ValueSource;
import spacetow.trace.proto.Body;
import spacetow.trace.proto.Contact;
import spacetow.trace.proto.Contacts;
import spacetow.trace.proto.Input;
import spacetow.trace.proto.State;

/**
 * docs/trace-format.md against the .proto files: every channel has its row (id, topic, schema),
 * and the field tables of the channels documented as tables name every field with its number and
 * nothing else.
 */
class TraceFormatDocTest {
    private static final String DOC = TraceFiles.read(TraceFiles.root().resolve("docs/trace-format.md"));

    @ParameterizedTest
    @EnumSource(TraceChannel.class)
    void everyChannelHasItsRowInTheChannelTable(TraceChannel channel) {
        String row = "| " + channel.id + " | `" + channel.topic + "` | `" + channel.schemaName + "` |";
        assertTrue(DOC.contains(row), "docs/trace-format.md has no channel row " + row);
    }

    @ParameterizedTest
    @ValueSource(strings = {"/input", "/state", "/contacts"})
    void theFieldTablesNameEveryFieldWithItsNumber(String topic) {
        Map<String, Integer> documented = fieldRows(section(topic));
        Map<String, Integer> declared = new TreeMap<>();
        for (Descriptor message : messages(topic)) {
            for (FieldDescriptor field : message.getFields()) {
                declared.put(field.getName(), field.getNumber());
            }
        }
        assertEquals(declared, documented, "the field tables of " + topic + " against its .proto");
    }

    private static List<Descriptor> messages(String topic) {
        return switch (topic) {
            case "/input" -> List.of(Input.getDescriptor());
            case "/state" -> List.of(State.getDescriptor(), Body.getDescriptor(), spacetow.trace.proto.Joint.getDescriptor());
            case "/contacts" -> List.of(Contacts.getDescriptor(), Contact.getDescriptor());
            default -> throw new IllegalArgumentException(topic);
        };
    }

    /** The text from the heading "### `topic`" to the next heading. */
    private static String section(String topic) {
        int start = DOC.indexOf("### `" + topic + "`");
        assertTrue(start >= 0, "no section for " + topic);
        int end = DOC.indexOf("\n#", start + 1);
        return DOC.substring(start, end < 0 ? DOC.length() : end);
    }

    /** Rows "| `a`, `b` | 4, 5 |" or "| `a`, ..., `e` | 3..7 |" of the section's tables: name to number. */
    private static Map<String, Integer> fieldRows(String section) {
        Map<String, Integer> rows = new TreeMap<>();
        for (String line : section.split("\n")) {
            String[] cells = line.split("\\|");
            if (cells.length < 3 || !cells[1].trim().startsWith("`") || !cells[2].trim().matches("[0-9., ]+")) {
                continue;
            }
            List<String> names = new ArrayList<>();
            for (String name : cells[1].split(",")) {
                names.add(name.trim().replace("`", ""));
            }
            List<Integer> numbers = numbers(cells[2].trim());
            assertEquals(names.size(), numbers.size(), "names and numbers of the row " + line);
            for (int i = 0; i < names.size(); i++) {
                rows.put(names.get(i), numbers.get(i));
            }
        }
        return rows;
    }

    private static List<Integer> numbers(String cell) {
        List<Integer> numbers = new ArrayList<>();
        if (cell.contains("..")) {
            String[] range = cell.split("\\.\\.");
            for (int n = Integer.parseInt(range[0].trim()); n <= Integer.parseInt(range[1].trim()); n++) {
                numbers.add(n);
            }
            return numbers;
        }
        for (String n : cell.split(",")) {
            numbers.add(Integer.parseInt(n.trim()));
        }
        return numbers;
    }
}
