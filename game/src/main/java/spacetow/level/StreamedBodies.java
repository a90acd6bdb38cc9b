package spacetow.level;

import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import spacetow.input.FormatException;

/**
 * A file's {@code bodies}, read one by one while the file is parsed ({@link NodeParser.Items}), so
 * that what is held is the bodies' definitions, not a tree of the whole file: each body's tree is
 * made into its {@link BodyDef} as soon as it has been read, and let go.
 *
 * <p>A body's mistake is kept, not thrown, until the reader comes to the bodies ({@link #read}):
 * the rest of the file is still parsed (a syntax error or a limit anywhere in it comes first, as
 * the whole file must be JSON before its meaning is checked), and the fields read before the bodies
 * (format, version, name, world) are still checked before them, so the error reported is the one
 * it would be if the whole file had been read first. After a mistake no more bodies are made, nor
 * their trees (the parser still reads and checks them as JSON): the first mistake is the one
 * reported.
 */
final class StreamedBodies implements NodeParser.Items {
    static final String FIELD = "bodies";

    private final JsonSource source;
    /** Named bodies in file order, for the unique-name check and the references of connectors and joints. */
    private final Map<String, BodyDef> byName = new LinkedHashMap<>();
    private final List<BodyDef> bodies = new ArrayList<>();
    private FormatException mistake;
    private Node placeholder;

    StreamedBodies(JsonSource source) {
        this.source = source;
    }

    /** No more bodies after a mistake: the first one is the one reported. */
    @Override
    public boolean wanted() {
        return mistake == null;
    }

    @Override
    public void item(int index, Node item) {
        try {
            bodies.add(BodyReader.body(Fields.item(source, FIELD, index, item), byName));
        } catch (FormatException e) {
            mistake = e;
        }
    }

    @Override
    public void streamedAs(Node array) {
        placeholder = array;
    }

    /**
     * The bodies of the file whose top level is {@code top}: the streamed ones, or the first
     * mistake among them; a {@code bodies} that was not an array is read (and refused) from the tree.
     */
    List<BodyDef> read(Fields top) {
        Node value = top.optional(FIELD);
        if (value == null || value != placeholder) {
            return top.list(FIELD, false, e -> BodyReader.body(e.object(), byName));
        }
        if (mistake != null) {
            throw mistake;
        }
        return bodies;
    }

    /** The named bodies read so far, by name in file order. */
    Map<String, BodyDef> byName() {
        return byName;
    }
}
