package spacetow.trace;

import java.io.IOException;
import java.nio.ByteBuffer;
import java.nio.charset.CharacterCodingException;
import java.nio.charset.CodingErrorAction;
import java.nio.charset.StandardCharsets;
import spacetow.mcap.Attachment;
import spacetow.mcap.AttachmentIndex;
import spacetow.mcap.McapIndexedReader;
import spacetow.mcap.MessageCursor;
import spacetow.mcap.MessageQuery;
import spacetow.mcap.MessageView;
import spacetow.trace.proto.Scene;

/**
 * The messages of one trace format read into {@link TraceContents}; {@link #finish} once the
 * {@code /scene} message is read, to take the level or scene file it names.
 */
interface TraceMessages {
    void add(MessageView view);

    default void finish(McapIndexedReader reader) throws IOException {
    }

    default void read(McapIndexedReader reader, MessageQuery query) throws IOException {
        MessageCursor cursor = reader.messages(query);
        for (MessageView view = cursor.next(); view != null; view = cursor.next()) {
            add(view);
        }
    }

    /** The messages of a trace of format {@code version}, read into {@code contents}. */
    static TraceMessages of(McapIndexedReader reader, int version, TraceContents contents) {
        if (version == TraceFormat.VERSION_1) {
            JsonMessages json = new JsonMessages(contents);
            return view -> json.add(view.channel().topic(), view.message().data());
        }
        ProtobufSchemas.check(reader.summary());
        ProtobufMessages protobuf = new ProtobufMessages(contents);
        return new TraceMessages() {
            @Override
            public void add(MessageView view) {
                protobuf.add(view.channel().topic(), view.message().sequence(), view.message().data());
            }

            @Override
            public void finish(McapIndexedReader r) throws IOException {
                source(r, protobuf.scene(), contents);
            }
        };
    }

    /** Format 2: the level or scene file, the attachment the {@code /scene} message names, checked against its hash. */
    private static void source(McapIndexedReader reader, Scene scene, TraceContents contents) throws IOException {
        if (scene == null) {
            throw new TraceFormatException("channel " + TraceFormat.SCENE + " has no message, expected one spacetow.Scene");
        }
        String name = scene.getSourceFile();
        for (AttachmentIndex index : reader.summary().attachmentIndexes()) {
            if (index.name().equals(name)) {
                Attachment attachment = reader.readAttachment(index);
                String sha = Sha256.hex(attachment.data());
                if (!sha.equals(scene.getSourceSha256())) {
                    throw new TraceFormatException("attachment " + name + " has SHA-256 " + sha
                            + " but the /scene message says " + scene.getSourceSha256());
                }
                contents.sourceFile = name;
                contents.sourceText = utf8(attachment.data(), name);
                return;
            }
        }
        throw new TraceFormatException("the /scene message names source file " + name
                + " but the trace has no attachment of that name, expected the level or scene file");
    }

    private static String utf8(byte[] data, String name) {
        try {
            return StandardCharsets.UTF_8.newDecoder().onMalformedInput(CodingErrorAction.REPORT)
                    .onUnmappableCharacter(CodingErrorAction.REPORT).decode(ByteBuffer.wrap(data)).toString();
        } catch (CharacterCodingException e) {
            throw new TraceFormatException("attachment " + name + " is not UTF-8 text, expected a level or scene file", e);
        }
    }
}
