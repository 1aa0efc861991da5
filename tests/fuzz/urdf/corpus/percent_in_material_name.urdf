<robot name="x"><material name="%0.0225]"/><link name="a"/></robot>
