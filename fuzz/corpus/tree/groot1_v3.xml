<?xml version="1.0"?>
<root main_tree_to_execute="BehaviorTree">
    <!-- ////////// -->
    <BehaviorTree ID="BehaviorTree">
        <Control ID="ReactiveFallback" name="ReactiveFallback">
            <SubTree ID="Avoid" __shared_blackboard="true"/>
            <Decorator ID="Repeati" name="twice" arg0="2">
                <Action ID="Movcv" name="Movcv" arg0="{vvote}" arg1="64"/>
            </Decorator>
        </Control>
    </BehaviorTree>
    <!-- ////////// -->
    <BehaviorTree ID="Avoid">
        <Control ID="ReactiveSequence" name="ReactiveSequence">
            <Condition ID="Ifsect" name="Ifsect" arg0="{vprox}" arg1="0" arg2="127"/>
            <Action ID="Mulav" name="Mulav" arg0="{vvote}" arg1="{vzero}" arg2="-5" arg3="{vprox}"/>
        </Control>
    </BehaviorTree>
    <!-- ////////// -->
    <TreeNodesModel>
        <Action ID="Movcv">
            <output_port name="arg0"/>
            <input_port name="arg1"/>
        </Action>
        <Decorator ID="Repeati">
            <input_port name="arg0"/>
        </Decorator>
    </TreeNodesModel>
    <!-- ////////// -->
</root>
